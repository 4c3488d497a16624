# The paper's second physical test (§V, Fig. 19), in simulation: the robot is shown one task
# once (the cup from the near point to the near target, no hypothesis). In each test the
# teacher starts the task and hands over; then a person's hand takes the cup and carries it
# slowly to the final point, and the robot's hand should follow it ("a simple, task-limited
# sensorimotor coordination"). The hand is the carry actuator (16 cm at 1 cm/s). The result
# is how the palm follows: its gap to the cup over time and its lag along the cup's path
# (attempts.csv: follow_*; the figure: scripts/plot_cup_following.py).
experiment: cup_following
seed: 1
scene: ../scenes/icub_table.yaml
physics_hz: 1000
control_hz: 20
record_hz: 10
plugins:
  arm: {plugin: joint_velocity}
  hand: {plugin: carry, params: {speed: 0.01}}   # a person's hand: 1 cm/s, "slowly"
  gaze: {plugin: color_gaze}             # the head tracks the red cup
  encoders: {plugin: joint_encoders}
  cup:
    plugin: cup_moving
    params:
      starts: {near: [-0.215, -0.24]}
      targets: {near: [-0.215, -0.08]}
      judge: follow                      # by how the palm follows the carried cup
      time_limit_s: 40
  teacher: {plugin: kinesthetic}
  network:
    plugin: predictive_hebbian
    params: {inputs: [encoders], delays: [0, 1.5, 3]}
  arbiter: {plugin: takeover}
phases:
  train: {attempts: 1, learn: true}
  # The teacher starts the task (its approach, as in cup_moving) and hands over at 12 s, when
  # the carry begins.
  test: {attempts: 3, takeover_s: 12, time_limit_s: 50}
