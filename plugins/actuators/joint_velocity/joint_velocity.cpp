// Actuator: executes a bus signal of joint velocities (deg/s) on the arm. The world holds
// each velocity until the next command and stops a joint at its limit; this plugin clamps
// the commands to each joint's speed limit (the scene's arm layout, paper Table II) and
// holds the joints that are not commanded (shoulder yaw) at a fixed angle. The command is
// mapped by channel name: a signal whose channels are not its joints, in order, is refused
// at load.
#include <algorithm>
#include <cmath>
#include <hebbsim/arm_layout.hpp>
#include <hebbsim/plugin.hpp>
#include <hebbsim/signals.hpp>
#include <stdexcept>

namespace {

constexpr double kDeg = M_PI / 180.0;

class JointVelocity : public hebbsim::Plugin {
 public:
  static std::vector<hebbsim::ParamSpec> parameters() {
    using hebbsim::ParamType;
    return {
        {"signal", ParamType::String, hebbsim::signals::kArmCommand,
         "bus signal to execute, one channel per joint (named after it), deg/s"},
        {"joints", ParamType::Strings, "[arm]",
         "the joints the channels drive, in channel order; `arm`: the scene's command layout "
         "(robot.command), whose speed limits clamp the commands"},
        {"hold", ParamType::Strings, "[shoulder_yaw]", "joints held at hold_angles"},
        {"hold_angles", ParamType::Doubles, "[7]", "deg, one per held joint"},
        hebbsim::ParamSpec{"hold_speed", ParamType::Double, "15",
                           "deg/s, the fastest a held joint moves back to its angle"}
            .above(0),
    };
  }

  void configure(const hebbsim::Params& params, hebbsim::Context& ctx) override {
    signal_ = params.get_string("signal");
    const hebbsim::World& world = ctx.world();
    std::vector<hebbsim::Channel> channels;
    try {
      channels =
          hebbsim::arm_channels(world, hebbsim::with_arm(params.get_strings("joints"), world));
    } catch (const std::exception& e) {
      params.fail("joints", e.what());
    }
    if (channels.empty()) params.fail("joints", "name at least one joint");
    ctx.reads(signal_, params.where("signal"), hebbsim::Need::Required, channels);
    hold_angles_ = params.get_doubles("hold_angles");
    const std::vector<std::string> hold = params.get_strings("hold");
    if (hold_angles_.size() != hold.size())
      params.fail("hold_angles", "needs one angle per held joint");
    hold_speed_ = params.get_double("hold_speed") * kDeg;
    auto lookup = [&](const std::string& key, const std::string& name) {
      try {
        return world.joint_index(name);
      } catch (const std::exception& e) {
        params.fail(key, e.what());
      }
    };
    for (const hebbsim::Channel& c : channels) {
      joints_.push_back(lookup("joints", c.name));
      max_speed_.push_back(c.max);
    }
    for (const std::string& n : hold) held_.push_back(lookup("hold", n));
  }

  void step(hebbsim::Context& ctx) override {
    hebbsim::World& world = ctx.edit_world();
    const hebbsim::Signal& command = ctx.bus().get(signal_);
    for (size_t i = 0; i < joints_.size(); ++i) {
      double deg_per_s = command.values[i];
      if (!std::isfinite(deg_per_s)) deg_per_s = 0;
      world.command_velocity(joints_[i],
                             std::clamp(deg_per_s, -max_speed_[i], max_speed_[i]) * kDeg);
    }
    // Held joints: return to the angle within one control period, at a bounded speed.
    for (size_t i = 0; i < held_.size(); ++i) {
      const double error = hold_angles_[i] * kDeg - world.joint_angle(held_[i]);
      world.command_velocity(held_[i],
                             std::clamp(error * ctx.rate_hz(), -hold_speed_, hold_speed_));
    }
  }

 private:
  std::string signal_;
  std::vector<double> max_speed_, hold_angles_;  // deg/s per channel; deg per held joint
  double hold_speed_ = 0;
  std::vector<int> joints_, held_;  // the world's joints: per channel, held
};

}  // namespace

HEBBSIM_PLUGIN(JointVelocity, Actuator, "joint_velocity",
               "drives the arm joints at the velocities of a bus signal (deg/s), mapped by "
               "channel name, clamped to the scene's speed limits");
