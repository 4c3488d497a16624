# Conditions 3 and 4 share their training.
extends: ../condition3.yaml
experiment: d40_hyp
phases:
  test_2s: {attempts: 40, takeover_s: 2, hypothesis: true}
