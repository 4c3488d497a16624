# Conditions 5 and 6 share their training.
extends: ../condition5.yaml
experiment: d20_nohyp
phases:
  test_2s: {attempts: 40, takeover_s: 2}
