# Conditions 1 and 2 learned with the plain Hebbian rule (plugins/networks/hebbian).
extends: ../pairs/d40_nohyp.yaml
experiment: d40_hebbian
plugins:
  network: {plugin: hebbian}
