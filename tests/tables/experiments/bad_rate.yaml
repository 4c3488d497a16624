experiment: bad
physics_hz: 1000
plugins:
  task:
    plugin: test_task
    rate_hz: 30
    params: {label: x}
phases:
  train: {attempts: 1}
