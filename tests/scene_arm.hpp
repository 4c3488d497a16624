// The arm's command layout of scenes/icub_table.yaml (robot.command, paper Table II), as the
// test worlds offer it (World::arm()): read from the scene, where it is declared once.
#pragma once

#include <hebbsim/world.hpp>
#include <vector>

#include "world/scene.hpp"

namespace hebbsim::testing {

inline const std::vector<ArmJoint>& scene_arm() {
  static const std::vector<ArmJoint> arm =
      scene::load(HEBBSIM_SOURCE_DIR "/scenes/icub_table.yaml").command;
  return arm;
}

}  // namespace hebbsim::testing
