# The random sphere has no variants to choose among.
extends: ../../../configs/random_sphere.yaml
experiment: variants_task_offers_none
phases:
  test: {variants: {distractor: [a]}}
