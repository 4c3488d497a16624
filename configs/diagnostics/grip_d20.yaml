# Conditions 5 and 6 with a cube that slips less on the hand (scenes/icub_table_grip.yaml):
# a probe.
extends: ../pairs/d20_nohyp.yaml
experiment: grip_d20
scene: ../../scenes/icub_table_grip.yaml
plugins:
  pushing: {params: {cube_friction: 1.0}}
