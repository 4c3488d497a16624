sweep: x
studies:
  a:
    experiment: ../../experiments/good.yaml
    conditions: {}
gird:
  seed: [1, 2]
