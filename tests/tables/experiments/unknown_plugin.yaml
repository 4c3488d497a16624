experiment: bad
plugins:
  task:
    plugin: test_tsak
    params: {label: x}
phases:
  train: {attempts: 1}
