# The paper's setup (Stoelen et al., Sec. IV): the iCub pushes a red cube to one of two
# targets; 40 training attempts by the teacher, then 40 test attempts in which the robot
# takes over. Conditions extend this file in a few lines. Parameters the paper does not give
# are chosen in docs/parameters.md.
experiment: base
seed: 1
scene: ../scenes/icub_table.yaml
physics_hz: 1000
control_hz: 20
record_hz: 10
plugins:
  arm: {plugin: joint_velocity}          # Table II joints at commanded velocities
  gaze: {plugin: gaze}                   # the head follows the left hand (not learned)
  encoders: {plugin: joint_encoders}     # Table I: 6 arm + 2 neck encoders
  pixels: {plugin: pixel_counters}       # Table I: 54 red/green/blue counters, left eye
  pushing:
    plugin: object_pushing
    params: {d: 0.04}                    # the cube starts in a d x d square
  teacher: {plugin: scripted}            # the demonstrator (a 6-DOF hand-velocity device)
  network:
    plugin: predictive_hebbian           # the learning and prediction networks
    params: {inputs: [encoders, pixels], delays: [0, 1.5, 3]}
  arbiter: {plugin: takeover}            # the teacher acts until takeover_s, then the network
phases:
  train: {attempts: 40, learn: true}
  test: {attempts: 40, takeover_s: 4}
