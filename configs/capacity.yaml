# Storage capacity (paper §VI): how many object-pushing tasks one network pair holds, learned
# one after the other and tested after each (configs/capacity/sequential.yaml: the forgetting
# curves, by target), or learned together (capacity/interleaved.yaml, N = 2, 3, 4; N = 1 is
# the sequential study's first stage), with the predictive rule and the plain Hebbian rule
# of the authors' earlier work, and the scripted teacher's own success per target as the
# ceiling. docs/capacity.md reads the result.
#   hebbsim sweep configs/capacity.yaml --jobs 2 --out out/capacity && hebbsim report out/capacity
sweep: capacity
seeds: 5
first_seed: 1000
studies:
  predictive:
    experiment: capacity/sequential.yaml
    conditions:
      pred_1: {phase: test_1, label: "predictive, 1 task learned", by: target}
      pred_2: {phase: test_2, label: "predictive, 2 tasks learned", by: target}
      pred_3: {phase: test_3, label: "predictive, 3 tasks learned", by: target}
      pred_4: {phase: test_4, label: "predictive, 4 tasks learned", by: target}
  hebbian:
    experiment: capacity/sequential.yaml
    demos_from: predictive             # the same demonstrations; only the network differs
    set: ["plugins.network.plugin=hebbian"]
    conditions:
      hebb_1: {phase: test_1, label: "plain Hebbian, 1 task learned", by: target}
      hebb_2: {phase: test_2, label: "plain Hebbian, 2 tasks learned", by: target}
      hebb_3: {phase: test_3, label: "plain Hebbian, 3 tasks learned", by: target}
      hebb_4: {phase: test_4, label: "plain Hebbian, 4 tasks learned", by: target}
  predictive_together_2:
    experiment: capacity/interleaved.yaml
    set:
      - "phases.train.attempts=40"
      - "phases.train.variants.pushing=[t4, t1]"
      - "phases.test.attempts=16"
      - "phases.test.variants.pushing=[t4, t1]"
    conditions:
      pred_all_2: {phase: test, label: "predictive, 2 tasks learned together"}
  predictive_together_3:
    experiment: capacity/interleaved.yaml
    set:
      - "phases.train.attempts=60"
      - "phases.train.variants.pushing=[t4, t1, t3]"
      - "phases.test.attempts=24"
      - "phases.test.variants.pushing=[t4, t1, t3]"
    conditions:
      pred_all_3: {phase: test, label: "predictive, 3 tasks learned together"}
  predictive_together_4:
    experiment: capacity/interleaved.yaml
    set:
      - "phases.train.attempts=80"
      - "phases.train.variants.pushing=[t4, t1, t3, t2]"
      - "phases.test.attempts=32"
      - "phases.test.variants.pushing=[t4, t1, t3, t2]"
    conditions:
      pred_all_4: {phase: test, label: "predictive, 4 tasks learned together"}
  hebbian_together_2:
    experiment: capacity/interleaved.yaml
    demos_from: predictive_together_2
    set:
      - "plugins.network.plugin=hebbian"
      - "phases.train.attempts=40"
      - "phases.train.variants.pushing=[t4, t1]"
      - "phases.test.attempts=16"
      - "phases.test.variants.pushing=[t4, t1]"
    conditions:
      hebb_all_2: {phase: test, label: "plain Hebbian, 2 tasks learned together"}
  hebbian_together_3:
    experiment: capacity/interleaved.yaml
    demos_from: predictive_together_3
    set:
      - "plugins.network.plugin=hebbian"
      - "phases.train.attempts=60"
      - "phases.train.variants.pushing=[t4, t1, t3]"
      - "phases.test.attempts=24"
      - "phases.test.variants.pushing=[t4, t1, t3]"
    conditions:
      hebb_all_3: {phase: test, label: "plain Hebbian, 3 tasks learned together"}
  hebbian_together_4:
    experiment: capacity/interleaved.yaml
    demos_from: predictive_together_4
    set:
      - "plugins.network.plugin=hebbian"
      - "phases.train.attempts=80"
      - "phases.train.variants.pushing=[t4, t1, t3, t2]"
      - "phases.test.attempts=32"
      - "phases.test.variants.pushing=[t4, t1, t3, t2]"
    conditions:
      hebb_all_4: {phase: test, label: "plain Hebbian, 4 tasks learned together"}
  teacher:
    experiment: capacity/teacher_only.yaml
    conditions:
      teacher: {phase: train_1, label: "the scripted teacher alone", by: target}
comparisons:
  - [pred_4, hebb_4]
  - [pred_all_4, hebb_all_4]
  - [pred_1, pred_4]
  - [pred_all_4, pred_4]
