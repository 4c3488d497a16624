# The scripted teacher alone on the capacity layout: its success per target is the ceiling
# the networks are read against (failed demonstrations are not learned).
extends: sequential.yaml
experiment: capacity_teacher_only
plugins:
  network: null
  arbiter: {params: {robot: '', stop: ''}}
phases:
  train_1: {attempts: 40, learn: false, variants: {pushing: [t1, t2, t3, t4]}}
  test_1: {attempts: 0}
  train_2: {attempts: 0}
  test_2: {attempts: 0}
  train_3: {attempts: 0}
  test_3: {attempts: 0}
  train_4: {attempts: 0}
  test_4: {attempts: 0}
