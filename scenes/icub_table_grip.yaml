# A probe of configs/diagnostics_seeds10.yaml, not a default: the hand holds the cube twice
# as hard sideways (robot-cube friction 1.0 with the experiment's cube_friction 1.0, against
# 0.5) while the cube slides on the table as before (sqrt(0.25 * 1.0) = 0.5). Do condition
# 1's stops come from the cube slipping off the hand?
extends: icub_table.yaml
table:
  friction: 0.25
