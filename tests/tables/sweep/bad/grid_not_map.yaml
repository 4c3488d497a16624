sweep: x
studies:
  a:
    experiment: ../../experiments/good.yaml
    conditions: {}
grid: [0.1, 0.2]
