experiment: bad
sead: 3
plugins:
  task: {plugin: test_task, params: {label: x}}
phases:
  train: {attempts: 1}
