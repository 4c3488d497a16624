# Conditions 1 and 2 share their training: one run, two test phases.
extends: ../condition1.yaml
experiment: d40_nohyp
phases:
  test_2s: {attempts: 40, takeover_s: 2}
