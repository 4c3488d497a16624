# Diagnostic (docs/reproduction.md): the paper's sweep on tuning seeds 1-20 with a teacher that
# repeats itself. Only the cube's start and the target vary between its attempts: no
# per-attempt spread of speeds or path, no tremor, the same reaction time and pause. Its
# baseline is configs/paper_seeds1.yaml (the same seeds, the teacher as configs/paper.yaml).
#   hebbsim sweep configs/diagnostics_repeatable.yaml --jobs 2 --out out/repeatable
extends: paper_seeds1.yaml
sweep: diagnostics_repeatable
studies:
  d40_nohyp:
    set: [&repeatable "plugins.teacher.params={variation: 0, path_spread: 0, noise: 0,
          reaction_s: [0.4, 0.4], pause_s: [0.2, 0.2]}"]
  d40_hyp: {set: [*repeatable]}
  d20_nohyp: {set: [*repeatable]}
  d20_hyp: {set: [*repeatable]}
  random_sphere: {set: [*repeatable]}
  vision_only: {set: [*repeatable]}
  hebbian: {set: ["phases.test.attempts=0", *repeatable]}
  two_button: {set: ["phases.train.attempts=0", *repeatable]}
