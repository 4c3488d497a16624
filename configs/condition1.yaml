# Condition 1: d = 40 mm, no hypothesis, the robot takes over after 4 s.
extends: base.yaml
experiment: condition1
