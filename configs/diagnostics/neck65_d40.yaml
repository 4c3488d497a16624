# Conditions 1 and 2 with Table I's neck pitch range (down to -65 deg): a diagnostic.
extends: ../pairs/d40_nohyp.yaml
experiment: neck65_d40
scene: ../../scenes/icub_table_neck65.yaml
