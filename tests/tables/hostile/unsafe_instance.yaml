# An instance name that would be a path: plugins name files after their instance.
extends: ../experiments/good.yaml
plugins:
  ../../task_outside:
    plugin: test_task
    params: {label: x}
