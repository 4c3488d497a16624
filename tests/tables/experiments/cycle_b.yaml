extends: cycle_a.yaml
experiment: b
