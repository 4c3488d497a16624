# Storage capacity (paper §VI): how many object-pushing tasks one network pair holds, learned
# one after the other, tested after each (configs/capacity/sequential.yaml), with the
# predictive rule and the plain Hebbian rule of the authors' earlier work, and the scripted
# teacher's own success per target as the ceiling. docs/capacity.md reads the result.
#   hebbsim sweep configs/capacity.yaml --jobs 2 --out out/capacity && hebbsim report out/capacity
sweep: capacity
seeds: 5
first_seed: 1000
studies:
  predictive:
    experiment: capacity/sequential.yaml
    conditions:
      predictive_1: {phase: test_1, label: "predictive, 1 task learned", by: target}
      predictive_2: {phase: test_2, label: "predictive, 2 tasks learned", by: target}
      predictive_3: {phase: test_3, label: "predictive, 3 tasks learned", by: target}
      predictive_4: {phase: test_4, label: "predictive, 4 tasks learned", by: target}
  hebbian:
    experiment: capacity/sequential.yaml
    set: ["plugins.network.plugin=hebbian"]
    conditions:
      hebbian_1: {phase: test_1, label: "plain Hebbian, 1 task learned", by: target}
      hebbian_2: {phase: test_2, label: "plain Hebbian, 2 tasks learned", by: target}
      hebbian_3: {phase: test_3, label: "plain Hebbian, 3 tasks learned", by: target}
      hebbian_4: {phase: test_4, label: "plain Hebbian, 4 tasks learned", by: target}
  teacher:
    experiment: capacity/teacher_only.yaml
    conditions:
      teacher: {phase: train_1, label: "the scripted teacher alone", by: target}
comparisons:
  - [predictive_4, hebbian_4]
  - [predictive_1, predictive_4]
