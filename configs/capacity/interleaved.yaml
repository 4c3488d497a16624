# Storage capacity, interleaved: the demonstrations of the first N tasks of the sequential
# order (t4, t1, t3, t2) shuffled together (balanced: each task once per block of N), 20 per
# task, then 8 tests per task. This is layout.yaml with N = 4; configs/capacity.yaml sets N.
extends: layout.yaml
experiment: capacity_interleaved
phases:
  train: {attempts: 80, variants: {pushing: [t4, t1, t3, t2]}}
  test: {attempts: 32, variants: {pushing: [t4, t1, t3, t2]}}
