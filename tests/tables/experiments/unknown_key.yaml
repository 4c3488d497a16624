experiment: bad
plugins:
  task:
    plugin: test_task
    params: {p_sucess: 0.6, label: x}
phases:
  train: {attempts: 1}
