# color_gaze with a saturation range upside down (only the hue may wrap around).
experiment: bad
scene: ../../../scenes/icub_table.yaml
plugins:
  gaze:
    plugin: color_gaze
    params:
      sat_min: 150
      sat_max: 60
phases:
  train: {attempts: 1}
