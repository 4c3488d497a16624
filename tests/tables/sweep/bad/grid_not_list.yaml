sweep: x
studies:
  a:
    experiment: ../../experiments/good.yaml
    conditions: {}
grid:
  plugins.task.params.p_success: 0.5
