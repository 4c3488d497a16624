# Conditions 5 and 6 learned with the plain Hebbian rule (plugins/networks/hebbian).
extends: ../pairs/d20_nohyp.yaml
experiment: d20_hebbian
plugins:
  network: {plugin: hebbian}
