// What both gaze plugins share: joint rates that turn a camera's optical axis towards a
// direction, least norm over the head joints, within their limits, at a bounded speed.
#pragma once

#include <Eigen/Core>
#include <hebbsim/params.hpp>
#include <hebbsim/world.hpp>
#include <string>
#include <vector>

namespace hebbsim::gaze {

// Rates (rad/s, one per joint) that turn the optical axis `axis` (unit, world frame)
// towards `direction` (unit, world frame) at `gain` rad/s per radian of error; all zero
// when the error is at most `dead_zone` (rad). The roll about the axis is ignored; a joint
// at a limit and asked to go further is left out and the others take over; the rates are
// scaled uniformly so that none exceeds `max_speed` (the direction is kept). `rest_pull`
// (rad/s per joint, or empty) is added where it does not move the optical axis: the eyes
// drawn back to their rest while the neck turns for them.
Eigen::VectorXd head_rates(const World& world, const std::vector<int>& joints,
                           const Eigen::Vector3d& axis, const Eigen::Vector3d& direction,
                           double gain, double dead_zone, double max_speed,
                           const Eigen::VectorXd& rest_pull = {});

// The joints named by parameter `param` (a ConfigError there for an unknown one or none).
std::vector<int> head_joints(const World& world, const Params& params, const std::string& param);

// A ConfigError at parameter `param` unless the scene has that camera; its spec.
const CameraSpec& find_camera(const World& world, const Params& params, const std::string& param);

}  // namespace hebbsim::gaze
