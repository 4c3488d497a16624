# Conditions 7 and 8 share their training.
extends: ../condition7.yaml
experiment: d20_hyp
phases:
  test_2s: {attempts: 40, takeover_s: 2, hypothesis: true}
