# Studies that learn from recorded demonstrations (the same seed) instead of simulating them
# again: condition 1 at two learning rates, its second grid cell from its first, and its
# network with vision only from it, as configs/paper.yaml and configs/eta_grid.yaml do.
sweep: test_demos
seeds: 1
first_seed: 1
studies:
  pushing:
    experiment: ../../../configs/condition1.yaml
    set: ["phases.train.attempts=3", "phases.train.time_limit_s=6", "phases.test.attempts=2"]
    demos_from: pushing
    conditions:
      pushed: {phase: test}
  vision:
    experiment: ../../../configs/vision_only.yaml
    set: ["phases.train.attempts=3", "phases.train.time_limit_s=6", "phases.test.attempts=2"]
    demos_from: pushing
    conditions:
      seen: {phase: test}
grid:
  plugins.network.params.eta: [0.002, 0.004]
