// Actuator: a gaze controller that keeps the left hand near the centre of the left eye's
// image by turning the neck and eyes (pitch, yaw, tilt, pan by default), at a bounded speed,
// as iCub's gaze controller does for a fixation point. Each tick: the rotation that would bring the
// optical axis onto the palm, scaled by a gain, is mapped to joint rates through the
// joints' axes (least squares, ignoring the roll about the optical axis).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <hebbsim/plugin.hpp>

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kAtLimit = 1e-6;  // rad

class Gaze : public hebbsim::Plugin {
 public:
  static std::vector<hebbsim::ParamSpec> parameters() {
    using hebbsim::ParamType;
    return {
        {"camera", ParamType::String, "left_eye", "the camera that fixates the hand"},
        {"joints", ParamType::Strings, "[neck_pitch, neck_yaw, eyes_tilt, eyes_pan]",
         "head joints the controller turns (it shares the rotation among them, least norm)"},
        hebbsim::ParamSpec{"gain", ParamType::Double, "3",
                           "1/s: angular rate per radian of gaze error"}
            .above(0),
        hebbsim::ParamSpec{"max_speed", ParamType::Double, "30",
                           "deg/s, the fastest any gaze joint turns"}
            .above(0),
        hebbsim::ParamSpec{"dead_zone", ParamType::Double, "0.5",
                           "deg: gaze errors below this are left alone"}
            .at_least(0),
        {"offset", ParamType::Doubles, "[0, 0, 0]",
         "m, fixation point relative to the palm, palm frame"},
    };
  }

  void configure(const hebbsim::Params& params, hebbsim::Context& ctx) override {
    camera_ = params.get_string("camera");
    gain_ = params.get_double("gain");
    max_speed_ = params.get_double("max_speed") * kDeg;
    dead_zone_ = params.get_double("dead_zone") * kDeg;
    std::vector<double> offset = params.get_doubles("offset");
    if (offset.size() != 3) params.fail("offset", "needs 3 numbers");
    offset_ = Eigen::Vector3d(offset[0], offset[1], offset[2]);
    const hebbsim::World& world = ctx.world();
    bool found = false;
    for (const hebbsim::CameraSpec& c : world.cameras()) found = found || c.name == camera_;
    if (!found) params.fail("camera", "no camera '" + camera_ + "' in the scene");
    for (const std::string& name : params.get_strings("joints")) {
      try {
        joints_.push_back(world.joint_index(name));
      } catch (const std::exception& e) {
        params.fail("joints", e.what());
      }
    }
    if (joints_.empty()) params.fail("joints", "needs at least one joint");
  }

  void step(hebbsim::Context& ctx) override {
    const hebbsim::World& world = ctx.world();
    const Eigen::Isometry3d eye = world.camera_pose(camera_);
    const Eigen::Vector3d target = world.hand_pose() * offset_;
    const Eigen::Vector3d axis = eye.linear().col(2);
    const Eigen::Vector3d to_target = (target - eye.translation()).normalized();
    const Eigen::Vector3d turn = axis.cross(to_target);
    const double error = std::atan2(turn.norm(), axis.dot(to_target));
    Eigen::VectorXd rates = Eigen::VectorXd::Zero(static_cast<long>(joints_.size()));
    if (error > dead_zone_) {
      const Eigen::Vector3d omega = gain_ * error * turn.normalized();
      // Only rotations that move the optical axis matter: project out the roll about it.
      const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - axis * axis.transpose();
      // A joint at a limit and asked to go further is left out, and the others take over
      // (the eyes finish a turn the neck cannot).
      std::vector<bool> free(joints_.size(), true);
      for (int pass = 0; pass < static_cast<int>(joints_.size()); ++pass) {
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3, static_cast<long>(joints_.size()));
        for (size_t j = 0; j < joints_.size(); ++j)
          if (free[j]) A.col(static_cast<long>(j)) = across * world.joint_axis(joints_[j]).second;
        rates = A.completeOrthogonalDecomposition().solve(across * omega);
        bool blocked = false;
        for (size_t j = 0; j < joints_.size(); ++j) {
          const auto [lower, upper] = world.joint_limits(joints_[j]);
          const double q = world.joint_angle(joints_[j]), r = rates[static_cast<long>(j)];
          if (free[j] && ((q >= upper - kAtLimit && r > 0) || (q <= lower + kAtLimit && r < 0))) {
            free[j] = false;
            blocked = true;
          }
        }
        if (!blocked) break;
      }
      const double fastest = rates.cwiseAbs().maxCoeff();
      if (fastest > max_speed_) rates *= max_speed_ / fastest;  // keep the direction
    }
    hebbsim::World& joints = ctx.edit_world();
    for (size_t j = 0; j < joints_.size(); ++j)
      joints.command_velocity(joints_[j], rates[static_cast<long>(j)]);
  }

 private:
  std::string camera_;
  double gain_ = 0, max_speed_ = 0, dead_zone_ = 0;
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();
  std::vector<int> joints_;
};

}  // namespace

HEBBSIM_PLUGIN(Gaze, Actuator, "gaze",
               "turns the neck and eyes so that the left hand stays near the image centre");
