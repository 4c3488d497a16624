sweep: x
studies:
  a:
    experiment: ../../experiments/good.yaml
    conditions: {}
  b:
    experiment: ../../experiments/good.yaml
    set: ["plugins.task.params.p_success=0.7"]
    demos_from: a
    conditions: {}
