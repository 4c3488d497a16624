# Bad scene for tests/test_world.cpp: a negative sleep speed.
extends: ../../../scenes/icub_table.yaml
physics:
  sleep: {after: 0.2, speed: -0.001}
