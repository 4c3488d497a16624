# What `hebbsim teach` puts in an experiment: a person in the teacher's place, at an input
# device. Plugin instances as an experiment declares them: `teacher` replaces every teacher
# of the experiment (`joints_teacher` with --joints), `device` is added unless the
# experiment has an instance of its plugin already (its `device` parameter is --device).
# The arbiter is left as it is: the person's hand-over button reaches it as
# control.request, which it must read (takeover's default rules do: share_control).
person:
  teacher: {plugin: manual}              # the person steers the palm
  joints_teacher: {plugin: joint_drag}   # --joints: the person turns the arm's joints
  device: {plugin: device}
