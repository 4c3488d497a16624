# Beyond the paper: condition 1 learned with the plain Hebbian rule of the authors' earlier
# work (no prediction term), to show what the predictive term does.
extends: condition1.yaml
experiment: hebbian
plugins:
  network: {plugin: hebbian}
