# Two grid paths, one inside the other: the inner one overwrites what the outer one set.
sweep: grid_overlap
seeds: 1
studies:
  small:
    experiment: ../experiments/good.yaml
    conditions:
      tested: {phase: test, label: "test phase"}
grid:
  plugins.task.params: [{p_success: 0.2}, {p_success: 0.4}]
  plugins.task.params.p_success: [0.6, 0.8]
