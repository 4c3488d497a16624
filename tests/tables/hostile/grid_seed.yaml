# A grid over the seed: every run sets its own, so its cells would be the same runs.
sweep: grid_seed
seeds: 1
studies:
  small:
    experiment: ../experiments/good.yaml
    conditions:
      tested: {phase: test, label: "test phase"}
grid:
  seed: [1, 2]
