sweep: test_sweep
seeds: 3
first_seed: 50
studies:
  base:
    experiment: ../experiments/good.yaml
    conditions:
      trained: {phase: train, label: "training phase", paper: 0.6}
      tested: {phase: test, label: "test phase", paper_note: "none"}
  easier:
    experiment: ../experiments/good.yaml
    set: ["plugins.task.params.p_success=0.95"]
    conditions:
      easy_test: {phase: test, label: "easy test"}
comparisons:
  - [trained, tested]
  - [tested, easy_test]
