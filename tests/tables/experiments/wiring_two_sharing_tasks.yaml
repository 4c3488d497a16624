# Two tasks that both share task.goal, run in the same phase.
extends: ../../../configs/condition1.yaml
experiment: wiring_two_sharing_tasks
plugins:
  buttons: {plugin: two_button}
phases:
  train: {attempts: 2}
