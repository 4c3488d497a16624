// Actuator: a gaze controller that keeps the left hand near the centre of the left eye's
// image by turning the neck and eyes (pitch, yaw, tilt, pan by default), at a bounded speed,
// as iCub's gaze controller does for a fixation point. Each tick: the rotation that would bring the
// optical axis onto the palm, scaled by a gain, is mapped to joint rates through the
// joints' axes (least squares, ignoring the roll about the optical axis).
#include <algorithm>
#include <cmath>
#include <hebbsim/plugin.hpp>

#include "head_turn.hpp"

namespace {

constexpr double kDeg = M_PI / 180.0;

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
        {"centre", ParamType::Strings, "[]",
         "joints drawn back to 0 deg while the others keep the gaze (the eyes, as iCub's "
         "gaze controller centres them and lets the neck carry the turn); none by default"},
        hebbsim::ParamSpec{"centre_gain", ParamType::Double, "1",
                           "1/s: how fast the centred joints return to 0 deg"}
            .above(0),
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
    hebbsim::gaze::find_camera(ctx.world(), params, "camera");
    joints_ = hebbsim::gaze::head_joints(ctx.world(), params, "joints");
    centre_gain_ = params.get_double("centre_gain");
    for (const int c : params.get_strings("centre").empty()
                           ? std::vector<int>{}
                           : hebbsim::gaze::head_joints(ctx.world(), params, "centre")) {
      const auto it = std::find(joints_.begin(), joints_.end(), c);
      if (it == joints_.end()) params.fail("centre", "names a joint that is not in joints");
      centred_.push_back(static_cast<int>(it - joints_.begin()));
    }
  }

  void step(hebbsim::Context& ctx) override {
    const hebbsim::World& world = ctx.world();
    const Eigen::Isometry3d eye = world.camera_pose(camera_);
    const Eigen::Vector3d target = world.hand_pose() * offset_;
    Eigen::VectorXd pull;
    if (!centred_.empty()) {
      pull = Eigen::VectorXd::Zero(static_cast<long>(joints_.size()));
      for (const int k : centred_) pull[k] = -centre_gain_ * world.joint_angle(joints_[k]);
    }
    const Eigen::VectorXd rates = hebbsim::gaze::head_rates(
        world, joints_, eye.linear().col(2), (target - eye.translation()).normalized(), gain_,
        dead_zone_, max_speed_, pull);
    hebbsim::World& joints = ctx.edit_world();
    for (size_t j = 0; j < joints_.size(); ++j)
      joints.command_velocity(joints_[j], rates[static_cast<long>(j)]);
  }

 private:
  std::string camera_;
  double gain_ = 0, max_speed_ = 0, dead_zone_ = 0, centre_gain_ = 1;
  std::vector<int> centred_;  // indices into joints_
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();
  std::vector<int> joints_;
};

}  // namespace

HEBBSIM_PLUGIN(Gaze, Actuator, "gaze",
               "turns the neck and eyes so that the left hand stays near the image centre");
