# The example task in the paper's setup: condition 1 with pushing judged at the left target
# only. Run with --plugin-path pointing at the example's build.
extends: ../../configs/condition1.yaml
experiment: left_target_only
plugins:
  pushing: {plugin: left_target_only}
