# A condition broken down by an attempts.csv column (the test task's steps per attempt).
sweep: by_sweep
seeds: 2
first_seed: 60
studies:
  base:
    experiment: ../experiments/good.yaml
    set: ["phases.test.attempts=12"]
    conditions:
      tested: {phase: test, label: "test phase", by: steps}
      trained: {phase: train, label: "training phase"}
