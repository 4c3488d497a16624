# The iCub upper body at a table: the simulated world of hebbsim (docs/world.md).
#
# Frame: the iCub root frame (origin at the waist, x backward, y to the robot's right,
# z up). Lengths in metres, angles in degrees, masses in kg, colours as names (below) or
# [r, g, b, a] in 0..1.
#
# Kinematics are iKin's (standard DH: Rz(theta + offset) Tz(d) Tx(a) Rx(alpha)): the left
# arm v2 and the left eye v2. Links with `fixed:` are welded at that angle (the torso).
# Shapes (`parts`) are written in the root frame with every joint at 0 deg (the arm hangs
# down, the head looks ahead) and move with their `link`; a part with `contact:` also
# collides, as spheres (the palm, fingers, wrist, forearm), under that contact name.
# Masses and inertias are approximations from the iCub CAD totals (arm about 1.8 kg,
# head about 1.2 kg), inertias as solid cylinders/boxes about the centre of mass, in root
# axes at the reference posture. The arm and head are driven kinematically, so their
# masses do not change their motion; they matter only for reported reaction forces.

physics:
  step: 0.002              # s, fixed step of the semi-explicit Euler integrator
  guard_period: 0.002      # s, how often joint limits and the arm's force limit act
  gravity: [0, 0, -9.81]
  contact:
    stiffness: 5000        # N/m per contact point (linear spring), for a body of reference_mass
    damping: 5             # N s/m per contact point, for a body of reference_mass
    reference_mass: 0.1    # kg: both scale with the lighter moving body's mass (same frequencies)
    transition_velocity: 0.03  # m/s, below it friction is viscous (no stick-slip)
  arm_force_limit: 8       # N: a link pressing harder stops moving further into it
  max_speed: 5             # m/s, any body faster than this is a blow-up
  sleep: true              # free objects at rest, out of the arm's reach, are held (docs/world.md)

colors:
  icub_white: [0.92, 0.92, 0.90, 1]
  icub_grey: [0.55, 0.56, 0.58, 1]
  icub_dark: [0.18, 0.18, 0.20, 1]
  skin: [0.30, 0.30, 0.32, 1]
  eye_black: [0.05, 0.05, 0.05, 1]
  eye_white: [0.97, 0.97, 0.97, 1]
  wood: [0.62, 0.45, 0.28, 1]
  floor: [0.45, 0.45, 0.47, 1]

robot:
  base: [[0, -1, 0, 0], [0, 0, -1, 0], [1, 0, 0, 0], [0, 0, 0, 1]]   # iKin H0
  chains:
    arm:   # left arm v2
      - {joint: torso_pitch, a: 0.032, d: 0, alpha: 90, offset: 0, fixed: 0}
      - {joint: torso_roll, a: 0, d: -0.0055, alpha: 90, offset: -90, fixed: 0}
      - {joint: torso_yaw, a: 0.0233647, d: -0.1433, alpha: -90, offset: 105, fixed: 0}
      - {joint: shoulder_pitch, a: 0, d: 0.10774, alpha: -90, offset: 90, limits: [-95.5, 5],
         mass: 0.2, com: [-0.011, -0.110, 0.175], inertia: [1.0e-4, 1.0e-4, 1.0e-4]}
      - {joint: shoulder_roll, a: 0, d: 0, alpha: 90, offset: -90, limits: [0, 160.8],
         mass: 0.3, com: [-0.011, -0.110, 0.160], inertia: [2.0e-4, 2.0e-4, 2.0e-4]}
      - {joint: shoulder_yaw, a: 0.015, d: 0.15228, alpha: -90, offset: 75, limits: [-37, 100],
         mass: 0.6, com: [-0.011, -0.110, 0.100], inertia: [1.3e-3, 1.3e-3, 2.7e-4]}
      - {joint: elbow, a: -0.015, d: 0, alpha: 90, offset: 0, limits: [5.5, 106],
         mass: 0.1, com: [-0.011, -0.110, 0.023], inertia: [3.0e-5, 3.0e-5, 3.0e-5]}
      - {joint: wrist_prosup, a: 0, d: 0.1413, alpha: 90, offset: -90, limits: [-50, 50],
         mass: 0.5, com: [-0.011, -0.110, -0.050], inertia: [9.0e-4, 9.0e-4, 1.8e-4]}
      - {joint: wrist_pitch, a: 0, d: 0, alpha: 90, offset: 90, limits: [-65, 10],
         mass: 0.05, com: [-0.011, -0.110, -0.118], inertia: [1.0e-5, 1.0e-5, 1.0e-5]}
      - {joint: wrist_yaw, a: 0.0625, d: -0.02598, alpha: 0, offset: 0, limits: [-25, 25],
         mass: 0.25, com: [-0.011, -0.098, -0.175], inertia: [2.0e-4, 2.0e-4, 8.0e-5]}
    head:  # left eye v2; the camera is the last frame (optical axis z)
      - {joint: torso_pitch, a: 0.032, d: 0, alpha: 90, offset: 0, fixed: 0}
      - {joint: torso_roll, a: 0, d: -0.0055, alpha: 90, offset: -90, fixed: 0}
      - {joint: torso_yaw, a: 0, d: -0.2233, alpha: -90, offset: -90, fixed: 0}
      - {joint: neck_pitch, a: 0.0095, d: 0, alpha: 90, offset: 90, limits: [-40, 30],
         mass: 0.2, com: [-0.006, 0, 0.262], inertia: [1.0e-4, 1.0e-4, 1.0e-4]}
      - {joint: neck_roll, a: 0, d: 0, alpha: -90, offset: -90, limits: [-70, 60],
         mass: 0.2, com: [-0.006, 0, 0.270], inertia: [1.0e-4, 1.0e-4, 1.0e-4]}
      - {joint: neck_yaw, a: -0.0509, d: 0.08205, alpha: -90, offset: 90, limits: [-55, 55],
         mass: 0.8, com: [-0.02, 0, 0.34], inertia: [3.0e-3, 3.0e-3, 3.0e-3]}
      - {joint: eyes_tilt, a: 0, d: -0.034, alpha: -90, offset: 0, limits: [-35, 15],
         mass: 0.02, com: [-0.056, -0.034, 0.347], inertia: [2.0e-6, 2.0e-6, 2.0e-6]}
      - {joint: eyes_pan, a: 0, d: 0, alpha: 90, offset: -90, limits: [-50, 50],
         mass: 0.02, com: [-0.056, -0.034, 0.347], inertia: [2.0e-6, 2.0e-6, 2.0e-6]}
  hand: wrist_yaw          # the palm frame is this link's DH frame
  # The arm as it is commanded (the paper's Table II), declared here once: the joints in
  # command order, each one's speed limit (deg/s) and the neurons a network codes its
  # velocity with. Teachers, the arbiter, the arm's actuator, networks and the report read
  # it; every arm command's channels are these joints in this order.
  command:
    - {joint: shoulder_pitch, max_speed: 15, neurons: 45}
    - {joint: shoulder_roll, max_speed: 15, neurons: 45}
    - {joint: elbow, max_speed: 15, neurons: 45}
    - {joint: wrist_prosup, max_speed: 15, neurons: 33}
    - {joint: wrist_pitch, max_speed: 15, neurons: 33}
    - {joint: wrist_yaw, max_speed: 20, neurons: 33}
  parts:
    # ---- torso, legs and the right arm: fixed (link: ground) ----
    - {link: ground, shape: box, center: [0.005, 0, 0.10], size: [0.10, 0.16, 0.17], color: icub_grey}
    - {link: ground, shape: box, center: [0.0, 0, 0.19], size: [0.12, 0.20, 0.08], color: icub_white}
    - {link: ground, shape: capsule, from: [0, -0.09, 0.175], to: [0, 0.09, 0.175], radius: 0.035, color: icub_white}
    - {link: ground, shape: box, center: [0.01, 0, 0.0], size: [0.10, 0.14, 0.06], color: icub_dark}
    - {link: ground, shape: cylinder, from: [0, 0, 0.22], to: [0, 0, 0.27], radius: 0.02, color: icub_dark}
    - {link: ground, shape: capsule, from: [0.0, -0.07, -0.04], to: [-0.20, -0.07, -0.12], radius: 0.045, color: icub_white}
    - {link: ground, shape: capsule, from: [0.0, 0.07, -0.04], to: [-0.20, 0.07, -0.12], radius: 0.045, color: icub_white}
    - {link: ground, shape: capsule, from: [-0.20, -0.07, -0.12], to: [-0.20, -0.07, -0.55], radius: 0.035, color: icub_white}
    - {link: ground, shape: capsule, from: [-0.20, 0.07, -0.12], to: [-0.20, 0.07, -0.55], radius: 0.035, color: icub_white}
    - {link: ground, shape: sphere, center: [-0.011, 0.110, 0.175], radius: 0.035, color: icub_white}
    - {link: ground, shape: capsule, from: [-0.011, 0.110, 0.175], to: [-0.011, 0.110, 0.023], radius: 0.03, color: icub_white}
    - {link: ground, shape: capsule, from: [-0.011, 0.110, 0.023], to: [-0.011, 0.110, -0.118], radius: 0.026, color: icub_white}
    - {link: ground, shape: box, center: [-0.011, 0.098, -0.160], size: [0.056, 0.028, 0.075], color: skin}
    # ---- left arm ----
    - {link: shoulder_pitch, shape: sphere, center: [-0.011, -0.110, 0.175], radius: 0.035, color: icub_white}
    - {link: shoulder_yaw, shape: capsule, from: [-0.011, -0.110, 0.150], to: [-0.011, -0.110, 0.023], radius: 0.03, color: icub_white}
    - {link: elbow, shape: cylinder, from: [-0.031, -0.110, 0.023], to: [0.009, -0.110, 0.023], radius: 0.026, color: icub_grey}
    - {link: wrist_prosup, shape: capsule, from: [-0.011, -0.110, 0.005], to: [-0.011, -0.110, -0.100], radius: 0.026, color: icub_white,
       contact: forearm}
    - {link: wrist_pitch, shape: sphere, center: [-0.011, -0.110, -0.118], radius: 0.022, color: icub_dark, contact: wrist}
    - {link: wrist_yaw, shape: box, center: [-0.011, -0.098, -0.160], size: [0.056, 0.028, 0.075], color: skin,
       contact: palm}
    - {link: wrist_yaw, shape: box, center: [-0.011, -0.094, -0.226], size: [0.056, 0.020, 0.057], color: skin,
       contact: finger}
    - {link: wrist_yaw, shape: capsule, from: [-0.035, -0.092, -0.140], to: [-0.055, -0.084, -0.180], radius: 0.009, color: skin,
       contact: thumb}
    # ---- head ----
    - {link: neck_yaw, shape: sphere, center: [-0.005, 0, 0.345], radius: 0.075, color: icub_white}
    - {link: neck_yaw, shape: box, center: [-0.040, 0, 0.300], size: [0.05, 0.09, 0.05], color: icub_white}
    - {link: neck_yaw, shape: sphere, center: [-0.056, 0.034, 0.347], radius: 0.014, color: eye_white}
    - {link: neck_yaw, shape: sphere, center: [-0.068, 0.034, 0.347], radius: 0.005, color: eye_black}
    - {link: eyes_pan, shape: sphere, center: [-0.056, -0.034, 0.347], radius: 0.014, color: eye_white}
    - {link: eyes_pan, shape: sphere, center: [-0.068, -0.034, 0.347], radius: 0.005, color: eye_black}

# Every attempt starts here (deg): the palm about 9 cm above the table top, behind the
# cube's start area, fingers pointing forward, ready to push away from the body; the gaze
# on the palm (the neck pitch sits at its iKin limit, the eyes tilt down the rest).
posture:
  shoulder_pitch: -5
  shoulder_roll: 12
  shoulder_yaw: 7
  elbow: 95
  wrist_prosup: -15
  wrist_pitch: -50
  wrist_yaw: 10
  neck_pitch: -40          # the head looks at the palm (what the gaze actuator converges to)
  neck_roll: 0
  neck_yaw: 14
  eyes_tilt: -17.5
  eyes_pan: -4

table:
  center: [-0.30, 0.0]     # x, y of the top's centre
  size: [0.40, 0.70]       # depth (x) and width (y) of the top
  top: -0.05               # height of the surface (5 cm below the waist, so the hand reaches it)
  thickness: 0.03
  leg_radius: 0.02
  color: wood
  friction: 0.5            # combined with an object's friction as sqrt(mu_table * mu_object)

floor:
  z: -0.60
  size: 3.0
  color: floor

cameras:
  - {name: left_eye, link: eyes_pan, width: 320, height: 240, fx: 257.34, fy: 257.34, cx: 160, cy: 120}
  # Third person, front-left of the robot, looking at the hand's workspace.
  - {name: overview, position: [-1.05, -0.75, 0.45], look_at: [-0.22, -0.08, -0.02],
     width: 640, height: 480, fov_y: 45}
