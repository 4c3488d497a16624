# Condition 7: d = 20 mm, hypotheses given, takeover after 4 s.
extends: condition5.yaml
experiment: condition7
phases:
  train: {hypothesis: true}
  test: {hypothesis: true}
