#include <hebbsim/arm_layout.hpp>
#include <stdexcept>

namespace hebbsim {

namespace {

const ArmJoint* find_arm_joint(const World& world, const std::string& name) {
  for (const ArmJoint& j : world.arm())
    if (j.joint == name) return &j;
  return nullptr;
}

}  // namespace

std::string arm_joint_names(const World& world) {
  std::string out;
  for (const ArmJoint& j : world.arm()) out += (out.empty() ? "" : ", ") + j.joint;
  return out.empty() ? "none: the scene declares no robot.command" : out;
}

std::vector<std::string> with_arm(const std::vector<std::string>& joints, const World& world) {
  std::vector<std::string> out;
  for (const std::string& j : joints)
    if (j == "arm")
      for (const ArmJoint& a : world.arm()) out.push_back(a.joint);
    else
      out.push_back(j);
  return out;
}

std::vector<Channel> arm_channels(const World& world) {
  return arm_channels(world, with_arm({"arm"}, world));
}

std::vector<Channel> arm_channels(const World& world, const std::vector<std::string>& joints) {
  std::vector<Channel> out;
  for (const std::string& name : joints) {
    const ArmJoint* j = find_arm_joint(world, name);
    if (!j)
      throw std::invalid_argument("'" + name + "' is not one of the arm's commanded joints (" +
                                  arm_joint_names(world) + ")");
    out.push_back({j->joint, -j->max_speed, j->max_speed, j->neurons, "deg/s"});
  }
  return out;
}

}  // namespace hebbsim
