experiment: bad
plugins:
  task:
    plugin: test_task
    params: {label: x, p_success: 1.5}
phases:
  train: {attempts: 1}
