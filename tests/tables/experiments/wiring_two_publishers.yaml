# A second encoder sensor on the signal the first one publishes.
extends: ../../../configs/condition1.yaml
experiment: wiring_two_publishers
plugins:
  arm_encoders: {plugin: joint_encoders}
