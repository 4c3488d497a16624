# The paper's first physical test (§V), in simulation: a red cup is moved from one of two
# points on the table to one of two targets to its right — four tasks, a hypothesis for
# each, one demonstration per task. The head tracks the cup by its colour (color_gaze), not
# the hand; the network sees the arm and neck encoders only (the paper: 7 arm joints and the
# neck yaw; joint_encoders gives Table I's 6 + 2). The teacher moves the arm's joints
# (kinesthetic): joint-space strokes between postures it finds by inverse kinematics.
# The layout (cup_moving's defaults): "to the right" as the robot sees it (+y, towards its
# midline), the way its left palm sweeps a cup; the starts clear of the resting hand.
experiment: cup_moving
seed: 1
scene: ../scenes/icub_table.yaml
physics_hz: 1000
control_hz: 20
record_hz: 10
plugins:
  arm: {plugin: joint_velocity}
  gaze: {plugin: color_gaze}             # red, hue 170-10: the cup
  encoders: {plugin: joint_encoders}
  cup: {plugin: cup_moving}              # four tasks, balanced: each once per four attempts
  teacher: {plugin: kinesthetic}
  network:
    plugin: predictive_hebbian
    params: {inputs: [encoders], delays: [0, 1.5, 3]}
  arbiter: {plugin: takeover}
phases:
  train: {attempts: 4, learn: true, hypothesis: true}
  # The paper's test: "user starting task; robot completing task". The kinesthetic
  # demonstration's approach takes 12-16 s (Table II's joint speeds), so the teacher hands
  # over as the hand comes down beside the cup, not at the cube tasks' 4 s.
  test: {attempts: 4, takeover_s: 12, hypothesis: true}
