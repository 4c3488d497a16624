# Diagnostic experiments (issue 15): each a single change that brings the simulated system
# closer to the paper's described one, run on tuning seeds (1 to 3) only, never on the
# reported ones (1000 and up). Conditions 1 and 2 (d = 40 mm) and 5 and 6 (d = 20 mm) each;
# the random sphere where the change bears on vision. docs/reproduction.md reads its table:
#   hebbsim sweep configs/diagnostics.yaml --jobs 2 --out out/diagnostics
# A study whose change is the network's alone learns from its baseline's recorded
# demonstrations (demos_from: the same seed, the same demonstrations; docs/architecture.md).
sweep: diagnostics
seeds: 3
first_seed: 1
studies:
  baseline_d40:
    experiment: pairs/d40_nohyp.yaml
    conditions:
      baseline_c1: {phase: test, label: "as configs/paper.yaml; condition 1"}
      baseline_c2: {phase: test_2s, label: "as configs/paper.yaml; condition 2"}
  baseline_d20:
    experiment: pairs/d20_nohyp.yaml
    conditions:
      baseline_c5: {phase: test, label: "as configs/paper.yaml; condition 5"}
      baseline_c6: {phase: test_2s, label: "as configs/paper.yaml; condition 6"}
  demo_done_d40:
    experiment: pairs/d40_nohyp.yaml
    set: ["plugins.pushing.params.demo_depth=0.6"]
    conditions:
      demo_done_c1: {phase: test, label: "demonstrations go on to the teacher's done; condition 1"}
      demo_done_c2: {phase: test_2s, label: "demonstrations go on to the teacher's done; condition 2"}
  demo_done_d20:
    experiment: pairs/d20_nohyp.yaml
    set: ["plugins.pushing.params.demo_depth=0.6"]
    conditions:
      demo_done_c5: {phase: test, label: "demonstrations go on to the teacher's done; condition 5"}
      demo_done_c6: {phase: test_2s, label: "demonstrations go on to the teacher's done; condition 6"}
  shared_d40:
    experiment: pairs/d40_nohyp.yaml
    set: ["plugins.arbiter.params.rules=[takeover, {rule: take_back, takeover_s: 4, drift_deg_s: 5, drift_s: 0.5}, stop]"]
    conditions:
      shared_c1: {phase: test, label: "shared control in training (take_back); condition 1"}
      shared_c2: {phase: test_2s, label: "shared control in training (take_back); condition 2"}
  shared_d20:
    experiment: pairs/d20_nohyp.yaml
    set: ["plugins.arbiter.params.rules=[takeover, {rule: take_back, takeover_s: 4, drift_deg_s: 5, drift_s: 0.5}, stop]"]
    conditions:
      shared_c5: {phase: test, label: "shared control in training (take_back); condition 5"}
      shared_c6: {phase: test_2s, label: "shared control in training (take_back); condition 6"}
  direct_d40:
    experiment: pairs/d40_nohyp.yaml
    set: ["plugins.teacher.params.approach=direct"]
    conditions:
      direct_c1: {phase: test, label: "teacher: direct approach, no pause; condition 1"}
      direct_c2: {phase: test_2s, label: "teacher: direct approach, no pause; condition 2"}
  direct_d20:
    experiment: pairs/d20_nohyp.yaml
    set: ["plugins.teacher.params.approach=direct"]
    conditions:
      direct_c5: {phase: test, label: "teacher: direct approach, no pause; condition 5"}
      direct_c6: {phase: test_2s, label: "teacher: direct approach, no pause; condition 6"}
  neck65_d40:
    experiment: diagnostics/neck65_d40.yaml
    conditions:
      neck65_c1: {phase: test, label: "neck pitch down to -65 deg (Table I); condition 1"}
      neck65_c2: {phase: test_2s, label: "neck pitch down to -65 deg (Table I); condition 2"}
  neck65_d20:
    experiment: diagnostics/neck65_d20.yaml
    conditions:
      neck65_c5: {phase: test, label: "neck pitch down to -65 deg (Table I); condition 5"}
      neck65_c6: {phase: test_2s, label: "neck pitch down to -65 deg (Table I); condition 6"}
  sync_d40:
    experiment: pairs/d40_nohyp.yaml
    demos_from: baseline_d40
    set: ["plugins.network.params.sync_period=1"]
    conditions:
      sync_c1: {phase: test, label: "weights copied to prediction every 1 s; condition 1"}
      sync_c2: {phase: test_2s, label: "weights copied to prediction every 1 s; condition 2"}
  sync_d20:
    experiment: pairs/d20_nohyp.yaml
    demos_from: baseline_d20
    set: ["plugins.network.params.sync_period=1"]
    conditions:
      sync_c5: {phase: test, label: "weights copied to prediction every 1 s; condition 5"}
      sync_c6: {phase: test_2s, label: "weights copied to prediction every 1 s; condition 6"}
  clamp_d40:
    experiment: pairs/d40_nohyp.yaml
    demos_from: baseline_d40
    set: ["plugins.network.params.clamp_codes=true"]
    conditions:
      clamp_c1: {phase: test, label: "codes clamped into their range; condition 1"}
      clamp_c2: {phase: test_2s, label: "codes clamped into their range; condition 2"}
  clamp_d20:
    experiment: pairs/d20_nohyp.yaml
    demos_from: baseline_d20
    set: ["plugins.network.params.clamp_codes=true"]
    conditions:
      clamp_c5: {phase: test, label: "codes clamped into their range; condition 5"}
      clamp_c6: {phase: test_2s, label: "codes clamped into their range; condition 6"}
  slow_d40:
    experiment: pairs/d40_nohyp.yaml
    set: ["plugins.teacher.params.speed=0.03", "plugins.teacher.params.push_speed=0.01125"]
    conditions:
      slow_c1: {phase: test, label: "slower demonstrations (x0.75 speeds); condition 1"}
      slow_c2: {phase: test_2s, label: "slower demonstrations (x0.75 speeds); condition 2"}
  slow_d20:
    experiment: pairs/d20_nohyp.yaml
    set: ["plugins.teacher.params.speed=0.03", "plugins.teacher.params.push_speed=0.01125"]
    conditions:
      slow_c5: {phase: test, label: "slower demonstrations (x0.75 speeds); condition 5"}
      slow_c6: {phase: test_2s, label: "slower demonstrations (x0.75 speeds); condition 6"}
  train80_d40:
    experiment: pairs/d40_nohyp.yaml
    set: ["phases.train.attempts=80"]
    conditions:
      train80_c1: {phase: test, label: "80 demonstrations (Fig. 11b's 40 more); condition 1"}
      train80_c2: {phase: test_2s, label: "80 demonstrations (Fig. 11b's 40 more); condition 2"}
  train80_d20:
    experiment: pairs/d20_nohyp.yaml
    set: ["phases.train.attempts=80"]
    conditions:
      train80_c5: {phase: test, label: "80 demonstrations (Fig. 11b's 40 more); condition 5"}
      train80_c6: {phase: test_2s, label: "80 demonstrations (Fig. 11b's 40 more); condition 6"}
  rates_d40:
    experiment: pairs/d40_nohyp.yaml
    set: ["control_hz=40", "plugins.network.params.learn_period=0.075"]
    conditions:
      rates_c1: {phase: test, label: "the paper's rates: predicting at 40 Hz, learning at 13.3 Hz; condition 1"}
      rates_c2: {phase: test_2s, label: "the paper's rates: predicting at 40 Hz, learning at 13.3 Hz; condition 2"}
  rates_d20:
    experiment: pairs/d20_nohyp.yaml
    set: ["control_hz=40", "plugins.network.params.learn_period=0.075"]
    conditions:
      rates_c5: {phase: test, label: "the paper's rates: predicting at 40 Hz, learning at 13.3 Hz; condition 5"}
      rates_c6: {phase: test_2s, label: "the paper's rates: predicting at 40 Hz, learning at 13.3 Hz; condition 6"}
  baseline_hyp:
    experiment: pairs/d40_hyp.yaml
    demos_from: baseline_d40
    conditions:
      baseline_c3: {phase: test, label: "as configs/paper.yaml; condition 3"}
      baseline_c4: {phase: test_2s, label: "as configs/paper.yaml; condition 4"}
  train80_hyp:
    experiment: pairs/d40_hyp.yaml
    demos_from: train80_d40
    set: ["phases.train.attempts=80"]
    conditions:
      train80_c3: {phase: test, label: "80 demonstrations (Fig. 11b's 40 more); condition 3"}
      train80_c4: {phase: test_2s, label: "80 demonstrations (Fig. 11b's 40 more); condition 4"}
  baseline_hyp20:
    experiment: pairs/d20_hyp.yaml
    demos_from: baseline_d20
    conditions:
      baseline_c7: {phase: test, label: "as configs/paper.yaml; condition 7"}
      baseline_c8: {phase: test_2s, label: "as configs/paper.yaml; condition 8"}
  # The teacher's first approach says nothing of the target (it heads behind the cube on
  # the bisector of both pushes and lines up only there): is a hypothesis label of use once
  # the arm's first seconds no longer tell the target? (docs/reproduction.md)
  neutral_d40:
    experiment: pairs/d40_nohyp.yaml
    set: ["plugins.teacher.params.approach=neutral"]
    conditions:
      neutral_c1: {phase: test, label: "teacher: target-neutral approach; condition 1"}
      neutral_c2: {phase: test_2s, label: "teacher: target-neutral approach; condition 2"}
  neutral_hyp:
    experiment: pairs/d40_hyp.yaml
    demos_from: neutral_d40
    set: ["plugins.teacher.params.approach=neutral"]
    conditions:
      neutral_c3: {phase: test, label: "teacher: target-neutral approach; condition 3"}
      neutral_c4: {phase: test_2s, label: "teacher: target-neutral approach; condition 4"}
  neutral_d20:
    experiment: pairs/d20_nohyp.yaml
    set: ["plugins.teacher.params.approach=neutral"]
    conditions:
      neutral_c5: {phase: test, label: "teacher: target-neutral approach; condition 5"}
      neutral_c6: {phase: test_2s, label: "teacher: target-neutral approach; condition 6"}
  neutral_hyp20:
    experiment: pairs/d20_hyp.yaml
    demos_from: neutral_d20
    set: ["plugins.teacher.params.approach=neutral"]
    conditions:
      neutral_c7: {phase: test, label: "teacher: target-neutral approach; condition 7"}
      neutral_c8: {phase: test_2s, label: "teacher: target-neutral approach; condition 8"}
  # A teacher who watches the prediction's RMSE (Fig. 4) can keep to movements the robot
  # predicts well: half the scripted teacher's variability (speeds, path, tremor). Do the
  # demonstrations' differences limit condition 1?
  steady_d40:
    experiment: pairs/d40_nohyp.yaml
    set: ["plugins.teacher.params.variation=0.1", "plugins.teacher.params.path_spread=0.005",
          "plugins.teacher.params.noise=0.002"]
    conditions:
      steady_c1: {phase: test, label: "teacher: half the variability; condition 1"}
      steady_c2: {phase: test_2s, label: "teacher: half the variability; condition 2"}
  steady_d20:
    experiment: pairs/d20_nohyp.yaml
    set: ["plugins.teacher.params.variation=0.1", "plugins.teacher.params.path_spread=0.005",
          "plugins.teacher.params.noise=0.002"]
    conditions:
      steady_c5: {phase: test, label: "teacher: half the variability; condition 5"}
      steady_c6: {phase: test_2s, label: "teacher: half the variability; condition 6"}
  after_buttons_d40:
    experiment: two_button.yaml
    weights_from: baseline_d40       # condition 1's trained weights, same seed
    weights_file: weights_train.npy
    set: ["phases.train.attempts=0"]
    conditions:
      after_buttons_c1: {phase: test_pushing, label: "condition 1 after learning two-button (the paper's study)"}
  after_buttons_unlearned_d40:
    experiment: two_button.yaml
    weights_from: baseline_d40
    weights_file: weights_train.npy
    set: ["phases.train.attempts=0", "phases.train_buttons.learn=false"]
    conditions:
      after_unlearned_c1: {phase: test_pushing, label: "condition 1 after the two-button demonstrations, not learned"}
  baseline_sphere:
    experiment: random_sphere.yaml
    conditions:
      baseline_sphere: {phase: test, label: "as configs/paper.yaml; random sphere"}
  neck65_sphere:
    experiment: diagnostics/neck65_sphere.yaml
    conditions:
      neck65_sphere: {phase: test, label: "neck pitch down to -65 deg (Table I); random sphere"}
  clamp_sphere:
    experiment: random_sphere.yaml
    demos_from: baseline_sphere
    set: ["plugins.network.params.clamp_codes=true"]
    conditions:
      clamp_sphere: {phase: test, label: "codes clamped into their range; random sphere"}
  # A probe, not a step towards the paper: the stop threshold halved (the paper's is 0.1) at
  # test time only (training never reads the stop, so the networks are the baseline's, and the
  # attempts pair with it). Do condition 1's failures stop just short, below 0.1?
  stop05_d40:
    experiment: pairs/d40_nohyp.yaml
    demos_from: baseline_d40
    set: ["plugins.network.params.stop_threshold=0.05"]
    conditions:
      stop05_c1: {phase: test, label: "probe: stop threshold 0.05 at test (the paper: 0.1); condition 1"}
      stop05_c2: {phase: test_2s, label: "probe: stop threshold 0.05 at test (the paper: 0.1); condition 2"}
  stop05_d20:
    experiment: pairs/d20_nohyp.yaml
    demos_from: baseline_d20
    set: ["plugins.network.params.stop_threshold=0.05"]
    conditions:
      stop05_c5: {phase: test, label: "probe: stop threshold 0.05 at test (the paper: 0.1); condition 5"}
      stop05_c6: {phase: test_2s, label: "probe: stop threshold 0.05 at test (the paper: 0.1); condition 6"}
comparisons:
  - [baseline_c1, demo_done_c1]
  - [baseline_c2, demo_done_c2]
  - [baseline_c5, demo_done_c5]
  - [baseline_c6, demo_done_c6]
  - [baseline_c1, shared_c1]
  - [baseline_c2, shared_c2]
  - [baseline_c5, shared_c5]
  - [baseline_c6, shared_c6]
  - [baseline_c1, direct_c1]
  - [baseline_c2, direct_c2]
  - [baseline_c5, direct_c5]
  - [baseline_c6, direct_c6]
  - [baseline_c1, neck65_c1]
  - [baseline_c2, neck65_c2]
  - [baseline_c5, neck65_c5]
  - [baseline_c6, neck65_c6]
  - [baseline_c1, sync_c1]
  - [baseline_c2, sync_c2]
  - [baseline_c5, sync_c5]
  - [baseline_c6, sync_c6]
  - [baseline_c1, clamp_c1]
  - [baseline_c2, clamp_c2]
  - [baseline_c5, clamp_c5]
  - [baseline_c6, clamp_c6]
  - [baseline_c1, slow_c1]
  - [baseline_c2, slow_c2]
  - [baseline_c5, slow_c5]
  - [baseline_c6, slow_c6]
  - [baseline_c1, train80_c1]
  - [baseline_c2, train80_c2]
  - [baseline_c5, train80_c5]
  - [baseline_c6, train80_c6]
  - [baseline_c3, train80_c3]
  - [baseline_c4, train80_c4]
  - [baseline_c1, rates_c1]
  - [baseline_c2, rates_c2]
  - [baseline_c5, rates_c5]
  - [baseline_c6, rates_c6]
  - [baseline_c1, after_buttons_c1]
  - [after_unlearned_c1, after_buttons_c1]
  - [baseline_c2, baseline_c4]
  - [train80_c2, train80_c4]
  - [baseline_sphere, clamp_sphere]
  - [baseline_sphere, neck65_sphere]
  - [baseline_c6, baseline_c8]
  - [baseline_c1, neutral_c1]
  - [baseline_c2, neutral_c2]
  - [baseline_c5, neutral_c5]
  - [baseline_c6, neutral_c6]
  - [neutral_c1, neutral_c3]
  - [neutral_c2, neutral_c4]
  - [neutral_c5, neutral_c7]
  - [neutral_c6, neutral_c8]
  - [baseline_c1, steady_c1]
  - [baseline_c2, steady_c2]
  - [baseline_c5, steady_c5]
  - [baseline_c6, steady_c6]
  - [baseline_c1, stop05_c1]
  - [baseline_c2, stop05_c2]
  - [baseline_c5, stop05_c5]
  - [baseline_c6, stop05_c6]
