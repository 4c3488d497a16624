#include "record/world_state.hpp"

#include <Eigen/Geometry>

namespace hebbsim {

std::vector<std::string> state_names(const World& world) {
  std::vector<std::string> names = {"attempt", "time_s"};
  for (const std::string& j : world.joint_names()) names.push_back(j + ".angle_rad");
  for (const std::string& j : world.joint_names()) names.push_back(j + ".rate_rad_s");
  for (const std::string& o : world.object_names())
    for (const char* part : {".x_m", ".y_m", ".z_m", ".qw", ".qx", ".qy", ".qz"})
      names.push_back(o + part);
  return names;
}

std::vector<double> run_state(const AttemptInfo& attempt, const World& world) {
  std::vector<double> s = {static_cast<double>(attempt.number), attempt.time_s};
  const int joints = static_cast<int>(world.joint_names().size());
  for (int j = 0; j < joints; ++j) s.push_back(world.joint_angle(j));
  for (int j = 0; j < joints; ++j) s.push_back(world.joint_velocity(j));
  const int objects = static_cast<int>(world.object_names().size());
  for (int o = 0; o < objects; ++o) {
    const Eigen::Isometry3d pose = world.object_pose(o);
    const Eigen::Quaterniond q(pose.rotation());
    s.insert(s.end(), {pose.translation().x(), pose.translation().y(), pose.translation().z(),
                       q.w(), q.x(), q.y(), q.z()});
  }
  return s;
}

}  // namespace hebbsim
