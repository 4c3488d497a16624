# A sensor publishing a signal that tasks share.
extends: ../../../configs/condition1.yaml
experiment: wiring_shared_published
plugins:
  encoders: {params: {signal: task.goal}}
