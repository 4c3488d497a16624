# A scene that is a device: read, it never ends.
extends: ../experiments/good.yaml
scene: /dev/zero
