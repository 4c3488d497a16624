experiment: bad
plugins:
  task:
    plugin: test_task
    params: {p_success: 0.5}
phases:
  train: {attempts: 1}
