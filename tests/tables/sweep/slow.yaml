# Runs of about a second each (the task steps half a million times per simulated second):
# long enough to kill a rank in the middle of one.
sweep: slow
seeds: 3
first_seed: 70
studies:
  slow:
    experiment: ../experiments/good.yaml
    set: ["physics_hz=500000", "control_hz=500000"]
    conditions:
      tested: {phase: test, label: "test phase"}
