# The random sphere with Table I's neck pitch range (down to -65 deg): a diagnostic.
extends: ../random_sphere.yaml
experiment: neck65_sphere
scene: ../../scenes/icub_table_neck65.yaml
