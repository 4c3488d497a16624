# Condition 8: d = 20 mm, hypotheses given, takeover after 2 s.
extends: condition7.yaml
experiment: condition8
phases:
  test: {takeover_s: 2}
