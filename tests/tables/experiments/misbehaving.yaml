# A world-free experiment with a task that breaks the rules (plugin_faults.csv sets fault).
experiment: misbehaving
seed: 3
physics_hz: 100
control_hz: 20
plugins:
  task: {plugin: misbehaving}
phases:
  only: {attempts: 2, time_limit_s: 2}
