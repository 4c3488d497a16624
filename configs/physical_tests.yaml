# The paper's two tests on the physical iCub (§V), in simulation, over seeds never tuned on:
#   cup_tasks: four cup tasks, one demonstration each, the head tracking the cup by colour
#     (configs/cup_moving.yaml; Fig. 18);
#   following: one task shown, then in each test a person's hand carries the cup slowly to
#     the final point and the robot's hand should follow it (configs/cup_following.yaml;
#     Fig. 19). Success: the palm stays (on average, while the cup moves) and ends within
#     5 cm of the cup's side. The same trained network is tested with the cup carried at
#     half and twice the speed: a hand that only replays its demonstration falls behind a
#     faster cup and runs ahead of a slower one. Also with the paper's inputs for these
#     tests (the arm and the neck yaw) and with the neck alone.
# Measured in docs/tasks.md.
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
  # The paper's input set for the cup tests: the arm encoders and the neck yaw only (its
  # 7 arm joints; here the 6 that move: the shoulder yaw is held). Trained on its own.
  following_arm_yaw:
    experiment: cup_following.yaml
    set: ["plugins.encoders.params.joints=[shoulder_pitch, shoulder_roll, elbow, wrist_prosup, wrist_pitch, wrist_yaw, neck_yaw]"]
    conditions:
      following_arm_yaw: {phase: test, label: "cup following, arm + neck yaw inputs, 1 cm/s"}
  following_arm_yaw_slow:
    experiment: cup_following.yaml
    weights_from: following_arm_yaw
    weights_file: weights_train.npy
    set: ["phases.train.attempts=0", "plugins.hand.params.speed=0.005",
          "plugins.encoders.params.joints=[shoulder_pitch, shoulder_roll, elbow, wrist_prosup, wrist_pitch, wrist_yaw, neck_yaw]"]
    conditions:
      following_arm_yaw_slow: {phase: test, label: "cup following, arm + neck yaw inputs, 0.5 cm/s"}
  following_arm_yaw_fast:
    experiment: cup_following.yaml
    weights_from: following_arm_yaw
    weights_file: weights_train.npy
    set: ["phases.train.attempts=0", "plugins.hand.params.speed=0.02",
          "plugins.encoders.params.joints=[shoulder_pitch, shoulder_roll, elbow, wrist_prosup, wrist_pitch, wrist_yaw, neck_yaw]"]
    conditions:
      following_arm_yaw_fast: {phase: test, label: "cup following, arm + neck yaw inputs, 2 cm/s"}
  # The head alone: the network knows only where the head looks.
  following_neck:
    experiment: cup_following.yaml
    set: ["plugins.encoders.params.joints=[neck_pitch, neck_yaw]"]
    conditions:
      following_neck: {phase: test, label: "cup following, neck inputs only, 1 cm/s"}
