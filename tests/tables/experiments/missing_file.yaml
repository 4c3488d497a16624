extends: no_such_base.yaml
experiment: a
