# A phase restricts object pushing to a target it does not have.
extends: ../../../configs/condition1.yaml
experiment: variants_unknown_name
phases:
  train: {attempts: 2, variants: {pushing: [lefft]}}
