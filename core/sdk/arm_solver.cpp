#include <Eigen/Dense>
#include <cmath>
#include <hebbsim/arm_solver.hpp>

namespace hebbsim {

std::vector<ParamSpec> ArmSolver::joint_parameters() {
  return {
      {"joints", ParamType::Strings,
       "[shoulder_pitch, shoulder_roll, elbow, wrist_prosup, wrist_pitch, wrist_yaw]",
       "the arm joints moved, in channel order (paper Table II)"},
      ParamSpec{"max_speed", ParamType::Doubles, "[15, 15, 15, 15, 15, 20]",
                "deg/s per joint: the command's range; the hand slows down so that none is "
                "exceeded"}
          .above(0),
      ParamSpec{"neurons", ParamType::Doubles, "[45, 45, 45, 33, 33, 33]",
                "population size per joint, for networks that code the command (Table II)"}
          .in(1, 10000),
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
       })
    specs.push_back(s);
  return specs;
}

void ArmSolver::configure(const Params& params, const World& world) {
  configure_joints(params, world);
  orientation_gain_ = params.get_double("orientation_gain");
  orientation_weight_ = params.get_double("orientation_weight");
  damping_ = params.get_double("damping");
}

void ArmSolver::configure_joints(const Params& params, const World& world) {
  const std::vector<std::string> names = params.get_strings("joints");
  if (names.empty()) params.fail("joints", "name at least one joint");
  const std::vector<double> max_speed = params.get_doubles("max_speed");
  const std::vector<double> neurons = params.get_doubles("neurons");
  if (max_speed.size() != names.size()) params.fail("max_speed", "needs one value per joint");
  if (neurons.size() != names.size()) params.fail("neurons", "needs one value per joint");
  joints_.clear(), limits_.clear(), max_deg_s_.clear(), channels_.clear();
  for (size_t i = 0; i < names.size(); ++i) {
    if (neurons[i] != std::floor(neurons[i]))
      params.fail("neurons", "population sizes are whole numbers");
    try {
      joints_.push_back(world.joint_index(names[i]));
    } catch (const std::exception& e) {
      params.fail("joints", e.what());
    }
    limits_.push_back(world.joint_limits(joints_.back()));
    max_deg_s_.push_back(max_speed[i]);
    channels_.push_back(
        {names[i], -max_speed[i], max_speed[i], static_cast<int>(neurons[i]), "deg/s"});
  }
}

std::vector<double> ArmSolver::solve(const World& world, const Eigen::Vector3d& v,
                                     const Eigen::Vector3d& tool,
                                     const Eigen::Matrix3d& hold) const {
  const Eigen::Index n = static_cast<Eigen::Index>(joints_.size());
  Eigen::MatrixXd jacobian = world.hand_jacobian(joints_);
  const Eigen::Matrix3d r = world.hand_pose().linear();
  // The steered point sits at offset R * tool from the palm origin: v = v_o - (R tool) x w.
  const Eigen::Vector3d offset = r * tool;
  Eigen::Matrix3d cross;
  cross << 0, -offset.z(), offset.y(), offset.z(), 0, -offset.x(), -offset.y(), offset.x(), 0;
  jacobian.topRows(3) -= cross * jacobian.bottomRows(3);
  Eigen::AngleAxisd error(hold * r.transpose());
  const Eigen::Vector3d omega = orientation_gain_ * error.angle() * error.axis();

  // Position first; the orientation hold only in what the position leaves free, so a
  // joint at its limit costs orientation, never the hand's path.
  std::vector<bool> free(joints_.size(), true);
  Eigen::VectorXd qdot = Eigen::VectorXd::Zero(n);
  for (int pass = 0; pass < 3; ++pass) {
    Eigen::MatrixXd jp = jacobian.topRows(3), jo = jacobian.bottomRows(3);
    for (Eigen::Index i = 0; i < n; ++i)
      if (!free[i]) jp.col(i).setZero(), jo.col(i).setZero();
    const Eigen::MatrixXd jp_pinv = damped_pinv(jp);
    const Eigen::VectorXd primary = jp_pinv * v;
    const Eigen::MatrixXd null = Eigen::MatrixXd::Identity(n, n) - jp_pinv * jp;
    const Eigen::MatrixXd jo_null = jo * null;
    qdot = primary + null * (orientation_weight_ * damped_pinv(jo_null) * (omega - jo * primary));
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
