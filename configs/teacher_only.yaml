# The teacher alone: 20 object-pushing demonstrations, no learning, no takeover.
extends: base.yaml
experiment: teacher_only
plugins:
  network: null
  arbiter: {params: {robot: '', stop: ''}}   # no network: the teacher acts throughout
phases:
  train: {attempts: 20, learn: false}
  test: {attempts: 0}
