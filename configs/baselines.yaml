# The paper's network beside two baselines on the same demonstrations (docs/baselines.md):
#   hebbsim sweep configs/baselines.yaml --jobs 2 --out out/baselines
#   scripts/baselines.py out/baselines
# The predictive Hebbian pair and the plain Hebbian rule run here (the plain rule learns
# from the pair's recorded demonstrations, demos_from); scripts/baselines.py trains
# behaviour cloning on the same recordings and rolls it out through hebbsim.Env from the
# same attempts (start positions, targets, the teacher's first seconds). Seeds 1000-1019,
# the reported seeds of configs/paper.yaml.
sweep: baselines
seeds: 20
first_seed: 1000
studies:
  d40_nohyp:
    experiment: pairs/d40_nohyp.yaml
    conditions:
      condition1: {phase: test, label: "d=40 mm, 4 s"}
      condition2: {phase: test_2s, label: "d=40 mm, 2 s"}
  d40_hebbian:
    experiment: baselines/d40_hebbian.yaml
    demos_from: d40_nohyp
    conditions:
      condition1_hebbian: {phase: test, label: "d=40 mm, 4 s, plain Hebbian"}
      condition2_hebbian: {phase: test_2s, label: "d=40 mm, 2 s, plain Hebbian"}
  d20_nohyp:
    experiment: pairs/d20_nohyp.yaml
    conditions:
      condition5: {phase: test, label: "d=20 mm, 4 s"}
      condition6: {phase: test_2s, label: "d=20 mm, 2 s"}
  d20_hebbian:
    experiment: baselines/d20_hebbian.yaml
    demos_from: d20_nohyp
    conditions:
      condition5_hebbian: {phase: test, label: "d=20 mm, 4 s, plain Hebbian"}
      condition6_hebbian: {phase: test_2s, label: "d=20 mm, 2 s, plain Hebbian"}
  two_button:
    experiment: two_button.yaml
    weights_from: d40_nohyp          # condition 1's trained weights, same seed (as paper.yaml)
    weights_file: weights_train.npy
    set: ["phases.train.attempts=0"]
    conditions:
      two_button_4s: {phase: test_buttons_4s, label: "two-button task, 4 s"}
      two_button_2s: {phase: test_buttons_2s, label: "two-button task, 2 s"}
  two_button_hebbian:
    experiment: baselines/two_button_hebbian.yaml
    weights_from: d40_hebbian
    weights_file: weights_train.npy
    demos_from: two_button
    set: ["phases.train.attempts=0"]
    conditions:
      two_button_4s_hebbian: {phase: test_buttons_4s, label: "two-button task, 4 s, plain Hebbian"}
      two_button_2s_hebbian: {phase: test_buttons_2s, label: "two-button task, 2 s, plain Hebbian"}
comparisons:
  - [condition1, condition1_hebbian]
  - [condition2, condition2_hebbian]
  - [condition5, condition5_hebbian]
  - [condition6, condition6_hebbian]
  - [two_button_4s, two_button_4s_hebbian]
  - [two_button_2s, two_button_2s_hebbian]
