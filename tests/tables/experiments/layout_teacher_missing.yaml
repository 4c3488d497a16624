# A teacher that commands only part of the arm.
extends: ../../../configs/condition1.yaml
experiment: layout_teacher_missing
plugins:
  teacher: {params: {joints: [shoulder_pitch, shoulder_roll, elbow]}}
