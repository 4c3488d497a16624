sweep: x
studies:
  a:
    experiment: ../../experiments/good.yaml
    demos_from: a
    conditions: {}
grid:
  plugins.task.params.p_success: [0.6, 0.7]
