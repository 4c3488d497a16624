# Storage capacity, sequential (paper §VI's open question): one network pair learns up to four
# object-pushing tasks, one after the other, and after each added task is tested on every task
# learned so far (the forgetting curves). A task is a target; the cube always starts in the
# same 20 mm square, so only the hypothesis (one channel per target, given in training and
# tests as in condition 3) and the teacher's first 4 s tell the tasks apart. Each task gets
# 20 demonstrations (condition 1's number per target) and 8 test attempts per stage.
#
# Four targets is what this scene holds: the left hand pushes the cube only to about x = -0.39
# and only away from the robot or to its left, so the targets lie on a quarter arc 7 cm
# around the start, 28 mm wide (the cube's centre must enter one), 2-3 mm apart.
# docs/capacity.md gives the measured limits and the scripted teacher's success per target.
#   hebbsim sweep configs/capacity.yaml --jobs 2 --out out/capacity
extends: ../condition3.yaml
experiment: capacity_sequential
plugins:
  pushing:
    params:
      d: 0.02
      target_size: [0.028, 0.028]
      targets: {t1: [-0.320, -0.269], t2: [-0.354, -0.266], t3: [-0.377, -0.234], t4: [-0.393, -0.200]}
phases:
  train: {attempts: 0}   # condition 3's phases: unused
  test: {attempts: 0}
  train_1: {attempts: 20, learn: true, hypothesis: true, variants: {pushing: [t4]}}
  test_1: {attempts: 8, takeover_s: 4, hypothesis: true, variants: {pushing: [t4]}}
  train_2: {attempts: 20, learn: true, hypothesis: true, variants: {pushing: [t1]}}
  test_2: {attempts: 16, takeover_s: 4, hypothesis: true, variants: {pushing: [t4, t1]}}
  train_3: {attempts: 20, learn: true, hypothesis: true, variants: {pushing: [t3]}}
  test_3: {attempts: 24, takeover_s: 4, hypothesis: true, variants: {pushing: [t4, t1, t3]}}
  train_4: {attempts: 20, learn: true, hypothesis: true, variants: {pushing: [t2]}}
  test_4: {attempts: 32, takeover_s: 4, hypothesis: true, variants: {pushing: [t4, t1, t3, t2]}}
