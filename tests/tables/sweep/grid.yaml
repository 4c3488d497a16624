# A grid over two --set paths, crossed with two studies and two seeds: 16 runs.
sweep: test_grid
seeds: 2
first_seed: 60
studies:
  base:
    experiment: ../experiments/good.yaml
    conditions:
      tested: {phase: test, label: "test phase"}
  longer:
    experiment: ../experiments/good.yaml
    set: ["phases.test.attempts=6"]
    conditions:
      tested_long: {phase: test, label: "longer test", by: label}
grid:
  plugins.task.params.p_success: [0.2, 0.8]
  plugins.task.params.max_s: [0.5, 1.5]
