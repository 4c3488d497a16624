# A world-free experiment the loader and scheduler tests share.
experiment: good
seed: 7
physics_hz: 100
control_hz: 20
plugins:
  task:
    plugin: test_task
    params: {p_success: 0.6, label: hello}
  arbiter:                  # no teacher, no network: the robot stops at takeover
    plugin: takeover
    params: {teacher: '', robot: '', stop: ''}
phases:
  train: {attempts: 5, learn: true}
  test: {attempts: 4, takeover_s: 1.0}
