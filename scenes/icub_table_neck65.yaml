# The scene with Table I's neck pitch range (down to -65 deg) instead of iKin's -40: a
# diagnostic (configs/diagnostics.yaml), not the default. Lists replace, so the head chain
# is given whole; only the neck_pitch limits differ.
extends: icub_table.yaml
robot:
  chains:
    head:  # left eye v2; the camera is the last frame (optical axis z)
      - {joint: torso_pitch, a: 0.032, d: 0, alpha: 90, offset: 0, fixed: 0}
      - {joint: torso_roll, a: 0, d: -0.0055, alpha: 90, offset: -90, fixed: 0}
      - {joint: torso_yaw, a: 0, d: -0.2233, alpha: -90, offset: -90, fixed: 0}
      - {joint: neck_pitch, a: 0.0095, d: 0, alpha: 90, offset: 90, limits: [-65, 30],
         mass: 0.2, com: [-0.006, 0, 0.262], inertia: [1.0e-4, 1.0e-4, 1.0e-4]}
      - {joint: neck_roll, a: 0, d: 0, alpha: -90, offset: -90, limits: [-70, 60],
         mass: 0.2, com: [-0.006, 0, 0.270], inertia: [1.0e-4, 1.0e-4, 1.0e-4]}
      - {joint: neck_yaw, a: -0.0509, d: 0.08205, alpha: -90, offset: 90, limits: [-55, 55],
         mass: 0.8, com: [-0.02, 0, 0.34], inertia: [3.0e-3, 3.0e-3, 3.0e-3]}
      - {joint: eyes_tilt, a: 0, d: -0.034, alpha: -90, offset: 0, limits: [-35, 15],
         mass: 0.02, com: [-0.056, -0.034, 0.347], inertia: [2.0e-6, 2.0e-6, 2.0e-6]}
      - {joint: eyes_pan, a: 0, d: 0, alpha: 90, offset: -90, limits: [-50, 50],
         mass: 0.02, com: [-0.056, -0.034, 0.347], inertia: [2.0e-6, 2.0e-6, 2.0e-6]}
