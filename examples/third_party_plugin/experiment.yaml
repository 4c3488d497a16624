# Loads the out-of-tree sensor; no scene, no task: attempts end at their time limit.
experiment: third_party_example
seed: 1
physics_hz: 100
control_hz: 20
plugins:
  wave:
    plugin: sine_sensor
    params: {frequency_hz: 1.0}
phases:
  listen: {attempts: 2, time_limit_s: 1.0}
