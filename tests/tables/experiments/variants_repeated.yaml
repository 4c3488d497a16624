# A variant named twice.
extends: ../../../configs/condition1.yaml
experiment: variants_repeated
phases:
  test: {variants: {pushing: [left, right, left]}}
