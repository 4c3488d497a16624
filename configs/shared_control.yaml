# Condition 1 with shared control during training (the paper's teacher "could switch between
# own and robot actuation"): in the training attempts the robot acts from 4 s on, and the
# scripted teacher takes control back for the rest of the attempt when the robot stops or
# drifts (its command more than 5 deg/s RMS from the teacher's for 0.5 s). The network learns
# only while the teacher acts, and keeps only successful attempts. A person does the same
# with the share-control button: `hebbsim teach configs/condition1.yaml`.
extends: condition1.yaml
experiment: shared_control
plugins:
  arbiter:
    params:
      rules: [takeover, {rule: take_back, takeover_s: 4, drift_deg_s: 5, drift_s: 0.5}, share_control, stop]
