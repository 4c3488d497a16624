# bench/sweep_mpi.sh: ten runs of a shortened condition 1 (6 training, 4 test attempts,
# everything on: physics, rendering, both networks), a few seconds each.
sweep: bench_efficiency
seeds: 10
first_seed: 1
studies:
  condition1:
    experiment: ../configs/condition1.yaml
    set: ["phases.train.attempts=6", "phases.test.attempts=4"]
    conditions:
      condition1: {phase: test, label: "shortened condition 1"}
