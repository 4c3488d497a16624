# A misspelled network input.
extends: ../../../configs/condition1.yaml
experiment: wiring_misspelled_input
plugins:
  network: {params: {inputs: [encoders, pixls]}}
