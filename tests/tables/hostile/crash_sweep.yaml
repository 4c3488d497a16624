# A study whose runs crash (SIGSEGV in a plugin) beside one that finishes.
sweep: crash
seeds: 1
first_seed: 1000
studies:
  crash:
    experiment: ../experiments/misbehaving.yaml
    set: ["plugins.task.params.fault=segfault"]
    conditions:
      only: {phase: only, label: "crashes"}
  fine:
    experiment: ../experiments/good.yaml
    conditions:
      tested: {phase: test, label: "finishes"}
