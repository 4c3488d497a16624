# Shared control during training beside plain condition 1, on tuning seeds (never the
# reported ones): `hebbsim sweep configs/shared_control_sweep.yaml --jobs 2 --out
# out/shared_control`, then scripts/shared_control_table.py out/shared_control.
sweep: shared_control
seeds: 4
first_seed: 1
studies:
  plain:
    experiment: condition1.yaml
    conditions:
      plain_c1: {phase: test, label: "condition 1 (teacher acts throughout training)"}
  shared:
    experiment: shared_control.yaml
    conditions:
      shared_c1: {phase: test, label: "condition 1, shared control during training"}
