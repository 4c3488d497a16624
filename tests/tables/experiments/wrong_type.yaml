experiment: bad
plugins:
  task:
    plugin: test_task
    params:
      label: x
      p_success: lots
phases:
  train: {attempts: 1}
