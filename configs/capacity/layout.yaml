# The capacity layout (configs/capacity.yaml): four object-pushing targets, one hypothesis
# channel each, the cube always starting in the same 20 mm square. Four targets is what this
# scene holds: the left hand pushes the cube only to about x = -0.39 and only away from the
# robot or to its left, so the targets lie on a quarter arc about 7 cm around the start,
# 28 mm wide (the cube's centre must enter one), 2-3 mm apart (docs/capacity.md: the layouts
# tried and the scripted teacher's success on each). Phases as condition 3 (hypotheses given
# in training and tests, takeover at 4 s): here 20 demonstrations and 8 tests per task.
extends: ../condition3.yaml
experiment: capacity
plugins:
  pushing:
    params:
      d: 0.02
      target_size: [0.028, 0.028]
      targets: {t1: [-0.320, -0.269], t2: [-0.354, -0.266], t3: [-0.377, -0.234], t4: [-0.393, -0.200]}
phases:
  train: {attempts: 80}
  test: {attempts: 32}
