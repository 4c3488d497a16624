sweep: x
studies:
  a:
    experiment: ../../experiments/good.yaml
    demos_from: b
    conditions: {}
  b:
    experiment: ../../experiments/good.yaml
    conditions: {}
