# Condition 2: d = 40 mm, no hypothesis, takeover after 2 s.
extends: base.yaml
experiment: condition2
phases:
  test: {takeover_s: 2}
