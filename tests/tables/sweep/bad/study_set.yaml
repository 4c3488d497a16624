sweep: x
studies:
  a:
    experiment: ../../experiments/good.yaml
    set: ["physics_hz=100", "plugins.task.params.p_succes=0.9"]
    conditions: {}
