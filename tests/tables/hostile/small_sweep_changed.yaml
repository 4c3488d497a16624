# small_sweep.yaml with its study changed.
sweep: small
seeds: 2
first_seed: 1000
studies:
  small:
    experiment: ../experiments/good.yaml
    set: ["plugins.task.params.p_success=0.7"]
    conditions:
      tested: {phase: test, label: "test phase"}
