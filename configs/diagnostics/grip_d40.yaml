# Conditions 1 and 2 with a cube that slips less on the hand (scenes/icub_table_grip.yaml):
# a probe.
extends: ../pairs/d40_nohyp.yaml
experiment: grip_d40
scene: ../../scenes/icub_table_grip.yaml
plugins:
  pushing: {params: {cube_friction: 1.0}}
