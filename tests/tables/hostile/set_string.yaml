# A study's set: written as one string instead of a list.
sweep: set_string
seeds: 1
studies:
  small:
    experiment: ../experiments/good.yaml
    set: "plugins.task.params.p_success=0.9"
    conditions:
      tested: {phase: test, label: "test phase"}
