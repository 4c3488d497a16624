# The teacher's joints in another order than the arm's command layout (the scene's
# robot.command): the arbiter maps the command by name, so this is refused at the joints.
extends: ../../../configs/condition1.yaml
experiment: layout_teacher_reordered
plugins:
  teacher: {params: {joints: [shoulder_roll, shoulder_pitch, elbow, wrist_prosup, wrist_pitch, wrist_yaw]}}
