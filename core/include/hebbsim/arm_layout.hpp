// The arm's command layout, which the scene declares once (robot.command, World::arm()):
// every plugin that commands, executes or codes the arm takes its joints, speed limits and
// population sizes from there, and names its channels after the joints.
#pragma once

#include <hebbsim/bus.hpp>
#include <hebbsim/export.hpp>
#include <hebbsim/world.hpp>
#include <string>
#include <vector>

namespace hebbsim {

// `joints` with every `arm` replaced by the arm's joints in command order (World::arm()).
HEBBSIM_API std::vector<std::string> with_arm(const std::vector<std::string>& joints,
                                              const World& world);
// The channels of a command of `joints` (arm joints): +-max_speed deg/s and the neurons to
// code each, from the arm's layout (World::arm()); the whole arm by default.
HEBBSIM_API std::vector<Channel> arm_channels(const World& world);
HEBBSIM_API std::vector<Channel> arm_channels(const World& world,
                                              const std::vector<std::string>& joints);
// "shoulder_pitch, shoulder_roll, ...": the arm's joints in order, for messages.
HEBBSIM_API std::string arm_joint_names(const World& world);

}  // namespace hebbsim
