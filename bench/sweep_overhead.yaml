# bench/sweep_mpi.sh: 96 world-free runs of a fraction of a second (mostly process start),
# to see what the coordinator costs per run when runs end as fast as they can.
sweep: bench_overhead
seeds: 96
first_seed: 1
studies:
  quick:
    experiment: ../tests/tables/experiments/good.yaml
    conditions:
      tested: {phase: test, label: "test phase"}
