# Sensitivity study 2 (Sec. IV-D2): condition 1 with a red sphere at a random place in a
# 400 mm square on the floor, a visual distractor.
extends: condition1.yaml
experiment: random_sphere
plugins:
  distractor: {plugin: random_sphere}
