# The paper's results table: `hebbsim sweep configs/paper.yaml --jobs 2 --out out/paper` (20 seeds,
# about 9 min on 2 cores); `--seeds 5` gives the 1000-1004 table of docs/paper_table.md.
# Seeds are replicates (teacher variability, cube positions, target order). The reported seeds
# start at 1000; parameters were chosen on seeds below 100 (docs/parameters.md). A study with
# demos_from learns from that study's recorded demonstrations (same seed) instead of
# simulating the same ones again; results are those of its own run (docs/architecture.md).
sweep: paper
# 20 seeds: a 10-point difference needs 4 to 22 of them for five of the six comparisons
# below (docs/reproduction.md); with 5 seeds, the intervals over seeds are up to 70 points wide.
seeds: 20
first_seed: 1000
studies:
  d40_nohyp:
    experiment: pairs/d40_nohyp.yaml
    conditions:
      condition1: {phase: test, label: "d=40 mm, no hypothesis, 4 s", paper: 0.925}
      # The paper prints no rate for conditions 2 and 4, only "a sharp drop" and that hypotheses
      # raise condition 2 by 29.2 % (relative, as its 92.5 -> 82.1 % is "a reduction of 11.2 %").
      # 24/40 -> 31/40 is the only pair of rates out of 40 that gives +29.2 %: inferred values.
      condition2: {phase: test_2s, label: "d=40 mm, no hypothesis, 2 s", paper: 0.60, paper_inferred: true,
                   paper_note: "24/40; the paper: a sharp drop"}
  d40_hyp:
    experiment: pairs/d40_hyp.yaml
    demos_from: d40_nohyp            # the same demonstrations: only the network's label differs
    conditions:
      condition3: {phase: test, label: "d=40 mm, hypothesis, 4 s"}
      condition4: {phase: test_2s, label: "d=40 mm, hypothesis, 2 s", paper: 0.775, paper_inferred: true,
                   paper_note: "31/40; the paper: condition 2 + 29.2 % (relative)"}
  d20_nohyp:
    experiment: pairs/d20_nohyp.yaml
    conditions:
      condition5: {phase: test, label: "d=20 mm, no hypothesis, 4 s"}
      condition6: {phase: test_2s, label: "d=20 mm, no hypothesis, 2 s"}
  d20_hyp:
    experiment: pairs/d20_hyp.yaml
    demos_from: d20_nohyp
    conditions:
      condition7: {phase: test, label: "d=20 mm, hypothesis, 4 s"}
      condition8: {phase: test_2s, label: "d=20 mm, hypothesis, 2 s"}
  two_button:
    experiment: two_button.yaml
    weights_from: d40_nohyp          # condition 1's trained weights, same seed
    weights_file: weights_train.npy
    set: ["phases.train.attempts=0"]
    conditions:
      two_button_4s: {phase: test_buttons_4s, label: "two-button task, 4 s", paper: 1.0}
      two_button_2s: {phase: test_buttons_2s, label: "two-button task, 2 s", paper: 1.0}
      after_two_button: {phase: test_pushing, label: "condition 1 after learning two-button", paper: 0.821}
  random_sphere:
    experiment: random_sphere.yaml
    conditions:
      random_sphere: {phase: test, label: "condition 1 with a random red sphere", paper: 0.925}
  vision_only:
    experiment: vision_only.yaml
    demos_from: d40_nohyp
    conditions:
      vision_only: {phase: test, label: "condition 1, vision input only", paper: 0.90}
  hebbian:                           # training only: the weight-growth figure of the report
    experiment: hebbian.yaml
    demos_from: d40_nohyp
    set: ["phases.test.attempts=0"]
    conditions: {}
# The differences the paper states, each with its interval (and a paired test where both
# conditions ran the same seeds from the same start positions).
comparisons:
  - [condition1, condition2]
  - [condition2, condition4]
  - [condition1, after_two_button]
  - [condition1, random_sphere]
  - [condition1, vision_only]
  - [condition6, condition2]    # the drop at 2 s needs the wide start square (d = 40 mm)
report:
  trajectories: {study: d40_nohyp, phase: test}
  pixel_weights: random_sphere
  baseline: hebbian
