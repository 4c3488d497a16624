experiment: broken
plugins:
  task: {plugin: test_task
phases: {}
