#include "head_turn.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace hebbsim::gaze {

namespace {
constexpr double kAtLimit = 1e-6;  // rad
}

Eigen::VectorXd head_rates(const World& world, const std::vector<int>& joints,
                           const Eigen::Vector3d& axis, const Eigen::Vector3d& direction,
                           double gain, double dead_zone, double max_speed,
                           const Eigen::VectorXd& rest_pull) {
  const long n = static_cast<long>(joints.size());
  Eigen::VectorXd rates = Eigen::VectorXd::Zero(n);
  const Eigen::Vector3d turn = axis.cross(direction);
  const double error = std::atan2(turn.norm(), axis.dot(direction));
  const bool pulled = rest_pull.size() == n && !rest_pull.isZero();
  if (error <= dead_zone && !pulled) return rates;
  const Eigen::Vector3d omega = error > dead_zone
                                    ? Eigen::Vector3d(gain * error * turn.normalized())
                                    : Eigen::Vector3d::Zero();
  // Only rotations that move the optical axis matter: project out the roll about it.
  const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - axis * axis.transpose();
  // A joint at a limit and asked to go further is left out, and the others take over
  // (the eyes finish a turn the neck cannot).
  std::vector<bool> free(joints.size(), true);
  for (long pass = 0; pass < n; ++pass) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3, n);
    for (long j = 0; j < n; ++j)
      if (free[j]) A.col(j) = across * world.joint_axis(joints[j]).second;
    const auto solver = A.completeOrthogonalDecomposition();
    rates = solver.solve(across * omega);
    // The rest pull only where it leaves the optical axis where it is (the null space of
    // A): the neck takes over the turn from the eyes, as iCub's gaze controller does.
    if (pulled) {
      Eigen::VectorXd pull = rest_pull;
      for (long j = 0; j < n; ++j)
        if (!free[j]) pull[j] = 0;
      rates += pull - solver.pseudoInverse() * (A * pull);
    }
    bool blocked = false;
    for (long j = 0; j < n; ++j) {
      const auto [lower, upper] = world.joint_limits(joints[j]);
      const double q = world.joint_angle(joints[j]), r = rates[j];
      if (free[j] && ((q >= upper - kAtLimit && r > 0) || (q <= lower + kAtLimit && r < 0))) {
        free[j] = false;
        blocked = true;
      }
    }
    if (!blocked) break;
  }
  const double fastest = rates.cwiseAbs().maxCoeff();
  if (fastest > max_speed) rates *= max_speed / fastest;  // keep the direction
  return rates;
}

std::vector<int> head_joints(const World& world, const Params& params, const std::string& param) {
  std::vector<int> joints;
  for (const std::string& name : params.get_strings(param)) {
    try {
      joints.push_back(world.joint_index(name));
    } catch (const std::exception& e) {
      params.fail(param, e.what());
    }
  }
  if (joints.empty()) params.fail(param, "needs at least one joint");
  return joints;
}

const CameraSpec& find_camera(const World& world, const Params& params, const std::string& param) {
  const std::string& name = params.get_string(param);
  for (const CameraSpec& c : world.cameras())
    if (c.name == name) return c;
  params.fail(param, "no camera '" + name + "' in the scene");
}

}  // namespace hebbsim::gaze
