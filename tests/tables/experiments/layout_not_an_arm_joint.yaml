# A joint the scene does not command.
extends: ../../../configs/condition1.yaml
experiment: layout_not_an_arm_joint
plugins:
  teacher: {params: {joints: [arm, shoulder_yaw]}}
