# color_gaze with a value above 255.
experiment: bad
scene: ../../../scenes/icub_table.yaml
plugins:
  gaze: {plugin: color_gaze, params: {val_max: 300, val_min: 10}}
phases:
  train: {attempts: 1}
