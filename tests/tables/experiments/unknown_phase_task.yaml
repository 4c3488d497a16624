experiment: bad
plugins:
  task: {plugin: test_task, params: {label: x}}
phases:
  train: {attempts: 1, tasks: [tsak]}
