# The paper's two tests on the physical iCub (§V), in simulation, over seeds never tuned on:
#   cup_tasks: four cup tasks, one demonstration each, the head tracking the cup by colour
#     (configs/cup_moving.yaml; Fig. 18);
#   following: one task shown, then in each test a person's hand carries the cup slowly to
#     the final point and the robot's hand should follow it (configs/cup_following.yaml;
#     Fig. 19). Success: the palm ends within 5 cm of the cup's side. The same trained
#     network is tested with the cup carried at half and twice the speed: a hand that only
#     replays its demonstration falls behind a faster cup and runs into a slower one.
# `hebbsim report OUT` draws the following error of every test (fig19_following).
sweep: physical_tests
seeds: 5
first_seed: 1000
studies:
  cup_tasks:
    experiment: cup_moving.yaml
    conditions:
      cup_tasks: {phase: test, label: "cup tasks (4), one demonstration each"}
  following:
    experiment: cup_following.yaml
    conditions:
      following: {phase: test, label: "cup following, carried at 1 cm/s"}
  following_slow:
    experiment: cup_following.yaml
    weights_from: following
    weights_file: weights_train.npy
    set: ["phases.train.attempts=0", "plugins.hand.params.speed=0.005"]
    conditions:
      following_slow: {phase: test, label: "cup following, carried at 0.5 cm/s"}
  following_fast:
    experiment: cup_following.yaml
    weights_from: following
    weights_file: weights_train.npy
    set: ["phases.train.attempts=0", "plugins.hand.params.speed=0.02"]
    conditions:
      following_fast: {phase: test, label: "cup following, carried at 2 cm/s"}
