# Condition 7: d = 20 mm, hypotheses given, takeover after 4 s.
extends: [condition5.yaml, condition3.yaml]
experiment: condition7
