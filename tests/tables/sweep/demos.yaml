# A study that learns from another's demonstrations (the same seed) instead of simulating
# them again: condition 1's network with vision only, as in configs/paper.yaml.
sweep: test_demos
seeds: 1
first_seed: 1
studies:
  pushing:
    experiment: ../../../configs/condition1.yaml
    set: ["phases.train.attempts=3", "phases.train.time_limit_s=6", "phases.test.attempts=2"]
    conditions:
      pushed: {phase: test}
  vision:
    experiment: ../../../configs/vision_only.yaml
    set: ["phases.train.attempts=3", "phases.train.time_limit_s=6", "phases.test.attempts=2"]
    demos_from: pushing
    conditions:
      seen: {phase: test}
