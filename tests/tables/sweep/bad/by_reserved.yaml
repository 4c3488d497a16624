sweep: bad
seeds: 1
studies:
  base:
    experiment: ../../experiments/good.yaml
    conditions:
      trained: {phase: train, by: success}
