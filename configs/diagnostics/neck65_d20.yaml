# Conditions 5 and 6 with Table I's neck pitch range (down to -65 deg): a diagnostic.
extends: ../pairs/d20_nohyp.yaml
experiment: neck65_d20
scene: ../../scenes/icub_table_neck65.yaml
