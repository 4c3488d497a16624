# Runs of about half a second (the task steps 200 000 times per simulated second), so that
# a kill lands inside one; two studies, one starting from the other's (a chain to resume).
sweep: kill
seeds: 3
first_seed: 1
studies:
  first:
    experiment: ../experiments/good.yaml
    set: ["physics_hz=200000", "control_hz=200000"]
    conditions:
      tested: {phase: test, label: "test phase"}
  second:
    experiment: ../experiments/good.yaml
    set: ["physics_hz=200000", "control_hz=200000", "plugins.task.params.p_success=0.8"]
    conditions:
      tested: {phase: test, label: "test phase"}
