# Sensitivity study 1 (paper Sec. IV-D1): after condition 1's training, learn a second task
# (press the green one of two spheres), test it at 4 s and 2 s, then test the original task.
# Run alone it trains condition 1 first; with condition 1's weights, skip that:
#   hebbsim run configs/two_button.yaml --load-weights out/condition1/weights_train.npy \
#     --set phases.train.attempts=0
extends: condition1.yaml
experiment: two_button
plugins:
  buttons: {plugin: two_button}
phases:
  train: {tasks: [pushing]}
  test: {attempts: 0}
  train_buttons: {attempts: 40, learn: true, tasks: [buttons]}
  test_buttons_4s: {attempts: 40, takeover_s: 4, tasks: [buttons]}
  test_buttons_2s: {attempts: 40, takeover_s: 2, tasks: [buttons]}
  test_pushing: {attempts: 40, takeover_s: 4, tasks: [pushing]}
