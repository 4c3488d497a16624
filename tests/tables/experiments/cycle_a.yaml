extends: cycle_b.yaml
experiment: a
