# Condition 4: d = 40 mm, hypotheses given, takeover after 2 s.
extends: condition3.yaml
experiment: condition4
phases:
  test: {takeover_s: 2}
