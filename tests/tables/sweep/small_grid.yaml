# Four quick runs (a grid of two values x two seeds): what the Slurm scripts' test submits.
sweep: test_small_grid
seeds: 2
first_seed: 80
studies:
  first:
    experiment: ../experiments/good.yaml
    conditions:
      tested: {phase: test, label: "test phase"}
grid:
  plugins.task.params.p_success: [0.3, 0.7]
