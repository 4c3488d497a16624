# A plugin whose create() returns nothing.
experiment: null_create
physics_hz: 100
plugins:
  task: {plugin: null_create}
phases:
  only: {attempts: 1}
