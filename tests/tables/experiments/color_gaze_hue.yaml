# color_gaze with a hue outside OpenCV's 0-179.
experiment: bad
scene: ../../../scenes/icub_table.yaml
plugins:
  gaze: {plugin: color_gaze, params: {hue_min: 200}}
phases:
  train: {attempts: 1}
