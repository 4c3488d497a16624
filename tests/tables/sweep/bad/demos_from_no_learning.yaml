sweep: x
studies:
  a:
    experiment: ../../experiments/good.yaml
    conditions: {}
  b:
    experiment: ../../experiments/good.yaml
    set: ["phases.train.learn=false"]
    demos_from: a
    conditions: {}
