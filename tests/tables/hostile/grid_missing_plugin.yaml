# A grid path into a plugin instance the experiment does not have.
sweep: grid_missing_plugin
seeds: 1
studies:
  small:
    experiment: ../experiments/good.yaml
    conditions:
      tested: {phase: test, label: "test phase"}
grid:
  plugins.nope.params.eta: [0.1, 0.2]
