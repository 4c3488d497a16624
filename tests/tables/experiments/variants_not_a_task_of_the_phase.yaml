# A phase chooses variants of a task it does not run.
extends: ../../../configs/two_button.yaml
experiment: variants_not_a_task_of_the_phase
phases:
  train_buttons: {variants: {pushing: [left]}}
