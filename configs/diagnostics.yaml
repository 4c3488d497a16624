# Why condition 1 falls short of the paper: condition 1 and 2 (shared training) under single
# changes, on tuning seeds (1, 2, ...), never the reported ones. docs/reproduction.md reads it.
#   hebbsim sweep configs/diagnostics.yaml --jobs 2 --out out/diagnostics
sweep: diagnostics
seeds: 2
first_seed: 1
studies:
  baseline:
    experiment: pairs/d40_nohyp.yaml
    conditions:
      c1: {phase: test, label: "as reported"}
      c2: {phase: test_2s, label: "as reported, 2 s"}
  centroid:
    experiment: pairs/d40_nohyp.yaml
    set: ["plugins.network.params.decoder=centroid"]
    conditions:
      c1_centroid: {phase: test, label: "centre-of-mass decoder"}
      c2_centroid: {phase: test_2s, label: "centre-of-mass decoder, 2 s"}
  more_training:
    experiment: pairs/d40_nohyp.yaml
    set: ["phases.train.attempts=80"]
    conditions:
      c1_80: {phase: test, label: "80 training attempts"}
      c2_80: {phase: test_2s, label: "80 training attempts, 2 s"}
  encoders_only:
    experiment: pairs/d40_nohyp.yaml
    set: ["plugins.network.params.inputs=[encoders]"]
    conditions:
      c1_enc: {phase: test, label: "encoders only"}
      c2_enc: {phase: test_2s, label: "encoders only, 2 s"}
