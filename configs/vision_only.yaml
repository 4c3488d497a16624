# Sensitivity study 3 (Sec. IV-D3): condition 1 with the pixel counters as the only input.
extends: condition1.yaml
experiment: vision_only
plugins:
  network: {params: {inputs: [pixels]}}
