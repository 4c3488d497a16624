# The two-button study with the plain Hebbian rule (plugins/networks/hebbian).
extends: ../two_button.yaml
experiment: two_button_hebbian
plugins:
  network: {plugin: hebbian}
