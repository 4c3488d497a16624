# The actuator reads a signal nobody publishes.
extends: ../../../configs/condition1.yaml
experiment: wiring_unpublished_read
plugins:
  arm: {params: {signal: arm.comand}}
