# An empty list of variants.
extends: ../../../configs/condition1.yaml
experiment: variants_empty
phases:
  test: {variants: {pushing: []}}
