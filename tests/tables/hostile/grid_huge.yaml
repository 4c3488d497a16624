# 9 axes of 10 values: 10^9 cells, refused before one is made.
sweep: grid_huge
seeds: 1
studies:
  small:
    experiment: ../experiments/good.yaml
    conditions:
      tested: {phase: test, label: "test phase"}
grid:
  plugins.task.params.a: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  plugins.task.params.b: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  plugins.task.params.c: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  plugins.task.params.d: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  plugins.task.params.e: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  plugins.task.params.f: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  plugins.task.params.g: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  plugins.task.params.h: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  plugins.task.params.i: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
