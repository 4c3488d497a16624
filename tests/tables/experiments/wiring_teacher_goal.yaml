# The teacher follows a goal nobody publishes.
extends: ../../../configs/condition1.yaml
experiment: wiring_teacher_goal
plugins:
  teacher: {params: {goal: task.gaol}}
