# A learning phase with no task: nothing would ever judge (and commit) what it learns.
experiment: learn_no_task
physics_hz: 100
control_hz: 20
plugins:
  arbiter: {plugin: takeover, params: {teacher: '', robot: '', stop: ''}}
phases:
  train: {attempts: 3, learn: true}
