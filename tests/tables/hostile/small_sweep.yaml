# One study, two seeds: the sweep the stale and corrupt rows start from.
sweep: small
seeds: 2
first_seed: 1000
studies:
  small:
    experiment: ../experiments/good.yaml
    conditions:
      tested: {phase: test, label: "test phase"}
