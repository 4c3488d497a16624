# An experiment handed to hebbsim sweep.
extends: ../../experiments/good.yaml
experiment: not_a_sweep
