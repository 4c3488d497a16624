# Condition 5: d = 20 mm, no hypothesis, takeover after 4 s.
extends: base.yaml
experiment: condition5
plugins:
  pushing: {params: {d: 0.02}}
