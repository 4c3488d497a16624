# The misbehaving task with an arbiter: an arm command on the bus, as a recorder needs.
experiment: misbehaving_recorded
seed: 3
physics_hz: 100
control_hz: 20
plugins:
  task: {plugin: misbehaving, params: {fault: throw_later}}
  arbiter:
    plugin: takeover
    params: {teacher: '', robot: '', stop: ''}
phases:
  only: {attempts: 2, time_limit_s: 2}
