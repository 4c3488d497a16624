# A breakdown by a column the task does not write.
sweep: by_missing
seeds: 1
first_seed: 60
studies:
  base:
    experiment: ../experiments/good.yaml
    conditions:
      tested: {phase: test, by: target}
