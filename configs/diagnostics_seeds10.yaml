# Diagnostics on ten tuning seeds (1 to 10), with their baseline (docs/reproduction.md): the
# steadier teacher of configs/diagnostics.yaml (on seeds 1-3 it raised condition 1 to 90 %
# and cost at d = 20 mm, on seeds 4-10 the reverse: three seeds resolve no difference below
# ~15 points), each of the teacher's variations switched off alone, a probe of condition 1's
# stops (a cube that slips less on the hand) and the learning rate.
#   hebbsim sweep configs/diagnostics_seeds10.yaml --jobs 2 --out out/diagnostics10
sweep: diagnostics_seeds10
seeds: 10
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
  # Which of the teacher's per-attempt variations costs condition 1 (all of them off together:
  # configs/diagnostics_repeatable.yaml): one at a time.
  fixed_speeds_d40:
    experiment: pairs/d40_nohyp.yaml
    set: ["plugins.teacher.params.variation=0"]
    conditions:
      fixed_speeds_c1: {phase: test, label: "teacher: the same speeds every attempt; condition 1"}
      fixed_speeds_c2: {phase: test_2s, label: "teacher: the same speeds every attempt; condition 2"}
  fixed_path_d40:
    experiment: pairs/d40_nohyp.yaml
    set: ["plugins.teacher.params.path_spread=0"]
    conditions:
      fixed_path_c1: {phase: test, label: "teacher: no path spread; condition 1"}
      fixed_path_c2: {phase: test_2s, label: "teacher: no path spread; condition 2"}
  no_tremor_d40:
    experiment: pairs/d40_nohyp.yaml
    set: ["plugins.teacher.params.noise=0"]
    conditions:
      no_tremor_c1: {phase: test, label: "teacher: no tremor; condition 1"}
      no_tremor_c2: {phase: test_2s, label: "teacher: no tremor; condition 2"}
  fixed_timing_d40:
    experiment: pairs/d40_nohyp.yaml
    set: ["plugins.teacher.params.reaction_s=[0.4, 0.4]", "plugins.teacher.params.pause_s=[0.2, 0.2]"]
    conditions:
      fixed_timing_c1: {phase: test, label: "teacher: the same reaction and pause; condition 1"}
      fixed_timing_c2: {phase: test_2s, label: "teacher: the same reaction and pause; condition 2"}
  grip_d40:
    experiment: diagnostics/grip_d40.yaml
    conditions:
      grip_c1: {phase: test, label: "probe: robot-cube friction 1.0 (0.5); condition 1"}
      grip_c2: {phase: test_2s, label: "probe: robot-cube friction 1.0 (0.5); condition 2"}
  grip_d20:
    experiment: diagnostics/grip_d20.yaml
    conditions:
      grip_c5: {phase: test, label: "probe: robot-cube friction 1.0 (0.5); condition 5"}
      grip_c6: {phase: test_2s, label: "probe: robot-cube friction 1.0 (0.5); condition 6"}
  # The learning rate, which the paper does not give, re-checked with today's model: chosen
  # at 0.002 on seeds 1-3 with older code ("larger rates did no better", docs/parameters.md).
  eta4_d40:
    experiment: pairs/d40_nohyp.yaml
    demos_from: baseline_d40
    set: ["plugins.network.params.eta=0.004"]
    conditions:
      eta4_c1: {phase: test, label: "learning rate 0.004 (0.002); condition 1"}
      eta4_c2: {phase: test_2s, label: "learning rate 0.004 (0.002); condition 2"}
  eta8_d40:
    experiment: pairs/d40_nohyp.yaml
    demos_from: baseline_d40
    set: ["plugins.network.params.eta=0.008"]
    conditions:
      eta8_c1: {phase: test, label: "learning rate 0.008 (0.002); condition 1"}
      eta8_c2: {phase: test_2s, label: "learning rate 0.008 (0.002); condition 2"}
  # Probes (not the paper's, which takes the most active neuron's value): does the winner-
  # take-all read-out's resolution (0.7-1.3 deg/s per neuron, Table II) cost condition 1?
  centroid_d40:
    experiment: pairs/d40_nohyp.yaml
    demos_from: baseline_d40
    set: ["plugins.network.params.decoder=centroid"]
    conditions:
      centroid_c1: {phase: test, label: "probe: centroid decoder (wta); condition 1"}
      centroid_c2: {phase: test_2s, label: "probe: centroid decoder (wta); condition 2"}
  gaussian_d40:
    experiment: pairs/d40_nohyp.yaml
    demos_from: baseline_d40
    set: ["plugins.network.params.decoder=gaussian"]
    conditions:
      gaussian_c1: {phase: test, label: "probe: gaussian decoder (wta); condition 1"}
      gaussian_c2: {phase: test_2s, label: "probe: gaussian decoder (wta); condition 2"}
comparisons:
  - [baseline_c1, steady_c1]
  - [baseline_c2, steady_c2]
  - [baseline_c5, steady_c5]
  - [baseline_c6, steady_c6]
  - [baseline_c1, fixed_speeds_c1]
  - [baseline_c1, fixed_path_c1]
  - [baseline_c1, no_tremor_c1]
  - [baseline_c1, fixed_timing_c1]
  - [baseline_c1, centroid_c1]
  - [baseline_c1, gaussian_c1]
  - [baseline_c1, grip_c1]
  - [baseline_c2, grip_c2]
  - [baseline_c5, grip_c5]
  - [baseline_c6, grip_c6]
  - [baseline_c1, eta4_c1]
  - [baseline_c2, eta4_c2]
  - [baseline_c1, eta8_c1]
  - [baseline_c2, eta8_c2]
