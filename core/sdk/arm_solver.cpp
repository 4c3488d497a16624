#include <Eigen/Dense>
#include <cmath>
#include <hebbsim/arm_solver.hpp>

namespace hebbsim {

std::vector<ParamSpec> ArmSolver::joint_parameters() {
  return {
      {"joints", ParamType::Strings, "[arm]",
       "the arm joints moved, in channel order; `arm`: the scene's command layout "
       "(robot.command: the joints in order, their speed limits and population sizes, paper "
       "Table II). Whoever reads the command maps it by name: another order is refused"},
  };
}

std::vector<ParamSpec> ArmSolver::parameters() {
  std::vector<ParamSpec> specs = joint_parameters();
  for (ParamSpec& s : std::vector<ParamSpec>{
           ParamSpec{"orientation_gain", ParamType::Double, "1.0",
                     "1/s, holding the palm's orientation"}
               .at_least(0),
           ParamSpec{"orientation_weight", ParamType::Double, "1.0",
                     "how much of the orientation correction to apply in the position's null space"}
               .in(0, 1),
           ParamSpec{"damping", ParamType::Double, "0.01", "damping of the least-squares inverse"}
               .at_least(0),
           ParamSpec{"effort", ParamType::Doubles, "[]",
                     "per joint (channel order), how much a person prefers not to move it: the "
                     "hand's motion is shared among the joints least-norm in rates scaled by "
                     "these (empty: all 1)"},
       })
    specs.push_back(s);
  return specs;
}

void ArmSolver::configure(const Params& params, const World& world) {
  configure_joints(params, world);
  orientation_gain_ = params.get_double("orientation_gain");
  orientation_weight_ = params.get_double("orientation_weight");
  damping_ = params.get_double("damping");
  effort_ = params.get_doubles("effort");
  if (!effort_.empty() && effort_.size() != joints_.size())
    params.fail("effort", "needs one value per joint, or none");
  for (const double e : effort_)
    if (!(e > 0)) params.fail("effort", "every effort must be above 0");
}

void ArmSolver::configure_joints(const Params& params, const World& world) {
  const std::vector<std::string> names = with_arm(params.get_strings("joints"), world);
  if (names.empty())
    params.fail("joints", "name at least one joint (the arm: " + arm_joint_names(world) + ")");
  joints_.clear(), limits_.clear(), max_deg_s_.clear(), channels_.clear();
  try {
    channels_ = arm_channels(world, names);
    for (const std::string& name : names) joints_.push_back(world.joint_index(name));
  } catch (const std::exception& e) {
    params.fail("joints", e.what());
  }
  for (size_t i = 0; i < names.size(); ++i) {
    limits_.push_back(world.joint_limits(joints_[i]));
    max_deg_s_.push_back(channels_[i].max);
  }
}

Location ArmSolver::layout_where(const Params& params, const std::string& otherwise) {
  return params.where(params.given("joints") ? "joints" : otherwise);
}

Eigen::MatrixXd ArmSolver::at_tool(Eigen::MatrixXd jacobian, const Eigen::Isometry3d& palm,
                                   const Eigen::Vector3d& tool) {
  // The point sits at offset R * tool from the palm origin: v = v_o - (R tool) x w.
  const Eigen::Vector3d offset = palm.linear() * tool;
  Eigen::Matrix3d cross;
  cross << 0, -offset.z(), offset.y(), offset.z(), 0, -offset.x(), -offset.y(), offset.x(), 0;
  jacobian.topRows(3) -= cross * jacobian.bottomRows(3);
  return jacobian;
}

// The arm's Jacobian for the point `tool` of the hand now.
static Eigen::MatrixXd tool_jacobian(const World& world, const std::vector<int>& joints,
                                     const Eigen::Vector3d& tool) {
  return ArmSolver::at_tool(world.hand_jacobian(joints), world.hand_pose(), tool);
}

std::vector<double> ArmSolver::solve(const World& world, const Eigen::Vector3d& v,
                                     const Eigen::Vector3d& tool,
                                     const Eigen::Matrix3d& hold) const {
  const Eigen::MatrixXd jacobian = tool_jacobian(world, joints_, tool);
  Eigen::AngleAxisd error(hold * world.hand_pose().linear().transpose());
  const Eigen::Vector3d omega = orientation_gain_ * error.angle() * error.axis();
  return solve_rows(world, v, jacobian.topRows(3), jacobian.bottomRows(3), omega);
}

std::vector<double> ArmSolver::solve_heading(const World& world, const Eigen::Vector3d& v,
                                             const Eigen::Vector3d& tool,
                                             const Eigen::Vector3d& axis,
                                             const Eigen::Vector2d& heading) const {
  const Eigen::MatrixXd jacobian = tool_jacobian(world, joints_, tool);
  const Eigen::Vector3d now = world.hand_pose().linear() * axis;
  // The turn about the vertical from the axis' heading now to the one wanted (none while
  // the axis points up or down: no heading to hold).
  const double turn = std::hypot(now.x(), now.y()) > 1e-6
                          ? std::atan2(now.x() * heading.y() - now.y() * heading.x(),
                                       now.x() * heading.x() + now.y() * heading.y())
                          : 0.0;
  const Eigen::VectorXd omega = Eigen::VectorXd::Constant(1, orientation_gain_ * turn);
  return solve_rows(world, v, jacobian.topRows(3), jacobian.row(5), omega);
}

std::vector<double> ArmSolver::solve_rows(const World& world, const Eigen::Vector3d& v,
                                          const Eigen::MatrixXd& position,
                                          const Eigen::MatrixXd& rotation,
                                          const Eigen::VectorXd& omega) const {
  const Eigen::Index n = static_cast<Eigen::Index>(joints_.size());
  // Position first; the orientation hold only in what the position leaves free, so a
  // joint at its limit costs orientation, never the hand's path.
  std::vector<bool> free(joints_.size(), true);
  Eigen::VectorXd qdot = Eigen::VectorXd::Zero(n);
  for (int pass = 0; pass < 3; ++pass) {
    Eigen::MatrixXd jp = position, jo = rotation;
    for (Eigen::Index i = 0; i < n; ++i)
      if (!free[i]) jp.col(i).setZero(), jo.col(i).setZero();
    // With efforts, least norm in the rates divided by sqrt(effort): solve for those, then
    // scale back (no efforts: the plain least-norm solution, computed as it always was).
    Eigen::VectorXd scale;
    if (!effort_.empty()) {
      scale = Eigen::Map<const Eigen::VectorXd>(effort_.data(), n).cwiseSqrt().cwiseInverse();
      jp = jp * scale.asDiagonal();
      jo = jo * scale.asDiagonal();
    }
    const Eigen::MatrixXd jp_pinv = damped_pinv(jp);
    const Eigen::VectorXd primary = jp_pinv * v;
    const Eigen::MatrixXd null = Eigen::MatrixXd::Identity(n, n) - jp_pinv * jp;
    const Eigen::MatrixXd jo_null = jo * null;
    qdot = primary + null * (orientation_weight_ * damped_pinv(jo_null) * (omega - jo * primary));
    if (!effort_.empty()) qdot = scale.asDiagonal() * qdot;
    bool changed = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double q = world.joint_angle(joints_[i]);
      const double margin = 2.0 * M_PI / 180;
      if (free[i] && ((q <= limits_[i].first + margin && qdot[i] < 0) ||
                      (q >= limits_[i].second - margin && qdot[i] > 0))) {
        free[i] = false;
        changed = true;
      }
    }
    if (!changed) break;
  }
  std::vector<double> deg(joints_.size());
  double scale = 1;
  for (size_t i = 0; i < deg.size(); ++i) {
    deg[i] = qdot[static_cast<Eigen::Index>(i)] * 180 / M_PI;
    scale = std::max(scale, std::abs(deg[i]) / max_deg_s_[i]);
  }
  for (double& d : deg) d /= scale;  // keeps the direction of the hand's motion
  return deg;
}

// Damped least-squares inverse: J^T (J J^T + lambda^2 I)^-1.
Eigen::MatrixXd ArmSolver::damped_pinv(const Eigen::MatrixXd& j) const {
  Eigen::MatrixXd jjt = j * j.transpose();
  jjt.diagonal().array() += damping_ * damping_;
  return j.transpose() * jjt.ldlt().solve(Eigen::MatrixXd::Identity(j.rows(), j.rows()));
}

}  // namespace hebbsim
