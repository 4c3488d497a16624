# Condition 6: d = 20 mm, no hypothesis, takeover after 2 s.
extends: condition5.yaml
experiment: condition6
phases:
  test: {takeover_s: 2}
