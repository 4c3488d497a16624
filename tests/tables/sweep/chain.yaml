# A study that starts from another's weights: level 1 of a job array.
sweep: test_chain
seeds: 2
first_seed: 1
studies:
  first:
    experiment: ../experiments/good.yaml
    conditions: {}
  second:
    experiment: ../experiments/good.yaml
    weights_from: first
    weights_file: weights_train.npy
    conditions: {}
grid:
  plugins.task.params.p_success: [0.3, 0.6]
