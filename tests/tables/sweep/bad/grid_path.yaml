sweep: x
studies:
  a:
    experiment: ../../experiments/good.yaml
    conditions: {}
grid:
  plugins.task.params.p_sucess: [0.2, 0.8]
