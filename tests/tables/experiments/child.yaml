extends: good.yaml
plugins:
  task:
    params: {p_success: 0.9}
phases:
  test: {attempts: 2}
