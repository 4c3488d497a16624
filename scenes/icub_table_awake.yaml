# The scene with every free object integrated at every step, also at rest (physics.sleep
# off, docs/world.md): the physics of hebbsim before objects slept, bit for bit. Slower; the
# paper's table is the same within a few attempts in 2600 (docs/performance.md).
extends: icub_table.yaml
physics:
  sleep: false
