// From a Cartesian velocity of a point of the hand to the arm's joint velocities, as a
// person steering the palm with a 6-DOF device does (the paper's teacher): through the hand
// Jacobian, position first (damped least squares), the palm's orientation held only in
// what the position leaves free, joints at their limits taken out and the rest solved
// again, then scaled uniformly into the joints' speed limits (the direction is kept). The
// scripted and the manual teachers share it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <hebbsim/arm_layout.hpp>
#include <hebbsim/bus.hpp>
#include <hebbsim/export.hpp>
#include <hebbsim/params.hpp>
#include <hebbsim/world.hpp>
#include <string>
#include <utility>
#include <vector>

namespace hebbsim {

class HEBBSIM_API ArmSolver {
 public:
  // joints (the arm's command layout by default), orientation_gain, orientation_weight,
  // damping, effort.
  static std::vector<ParamSpec> parameters();
  // Reads those parameters (errors at the offending one), the joints' limits and their
  // speed limits and population sizes from the arm's layout (World::arm()).
  void configure(const Params& params, const World& world);
  // Only the joints' part, for a teacher that commands joints without solving for the
  // hand: then solve() is not to be called.
  static std::vector<ParamSpec> joint_parameters();
  void configure_joints(const Params& params, const World& world);
  // Where the command's layout was written, for errors: `joints` when given, else the key
  // `otherwise` (the signal it is published on).
  static Location layout_where(const Params& params, const std::string& otherwise);

  // The command's channels: one per joint, +-max_speed deg/s, the neurons to code it.
  const std::vector<Channel>& channels() const { return channels_; }
  std::size_t joints() const { return joints_.size(); }
  // The joints' world indices, limits (rad) and speed limits (deg/s), in channel order.
  const std::vector<int>& joint_ids() const { return joints_; }
  const std::vector<std::pair<double, double>>& limits() const { return limits_; }
  const std::vector<double>& max_speed() const { return max_deg_s_; }

  // A palm Jacobian (6 x n: linear rows of the palm's origin, then angular) for the point
  // `tool` of the hand (palm frame), the palm at `palm`: linear rows for that point.
  static Eigen::MatrixXd at_tool(Eigen::MatrixXd jacobian, const Eigen::Isometry3d& palm,
                                 const Eigen::Vector3d& tool);

  // Joint velocities (deg/s) that move `tool` (a point in the palm frame) at `v` (m/s, world
  // frame) while turning the palm towards the orientation `hold` (world frame).
  std::vector<double> solve(const World& world, const Eigen::Vector3d& v,
                            const Eigen::Vector3d& tool, const Eigen::Matrix3d& hold) const;
  // As solve(), but holding only the heading of one axis of the palm: `axis` (palm frame)
  // turned about the vertical towards `heading` (world, horizontal); its tilt is free, so
  // the wrist is not driven into its limits to keep the whole orientation.
  std::vector<double> solve_heading(const World& world, const Eigen::Vector3d& v,
                                    const Eigen::Vector3d& tool, const Eigen::Vector3d& axis,
                                    const Eigen::Vector2d& heading) const;

 private:
  std::vector<double> solve_rows(const World& world, const Eigen::Vector3d& v,
                                 const Eigen::MatrixXd& position, const Eigen::MatrixXd& rotation,
                                 const Eigen::VectorXd& omega) const;
  Eigen::MatrixXd damped_pinv(const Eigen::MatrixXd& j) const;

  std::vector<int> joints_;
  std::vector<std::pair<double, double>> limits_;  // rad
  std::vector<double> max_deg_s_;
  std::vector<Channel> channels_;
  double orientation_gain_ = 1, orientation_weight_ = 1, damping_ = 0.01;
  std::vector<double> effort_;  // per joint; empty: all 1
};

}  // namespace hebbsim
