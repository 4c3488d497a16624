# Condition 3: d = 40 mm, one hypothesis per target given, takeover after 4 s.
extends: base.yaml
experiment: condition3
phases:
  train: {hypothesis: true}
  test: {hypothesis: true}
