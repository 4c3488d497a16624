// Actuator: executes a bus signal of joint velocities (deg/s) on the arm. The world holds
// each velocity until the next command and stops a joint at its limit; this plugin clamps
// the commands to the actuator ranges (Table II) and holds the joints that are not
// commanded (shoulder yaw) at a fixed angle.
#include <algorithm>
#include <cmath>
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
         "bus signal to execute, one channel per joint, deg/s"},
        {"joints", ParamType::Strings,
         "[shoulder_pitch, shoulder_roll, elbow, wrist_prosup, wrist_pitch, wrist_yaw]",
         "the world joints the channels drive, in channel order"},
        hebbsim::ParamSpec{"max_speed", ParamType::Doubles, "[15, 15, 15, 15, 15, 20]",
                           "deg/s per joint: commands are clamped to +-max_speed (paper Table II)"}
            .above(0),
        {"hold", ParamType::Strings, "[shoulder_yaw]", "joints held at hold_angles"},
        {"hold_angles", ParamType::Doubles, "[7]", "deg, one per held joint"},
        hebbsim::ParamSpec{"hold_speed", ParamType::Double, "15",
                           "deg/s, the fastest a held joint moves back to its angle"}
            .above(0),
    };
  }

  void configure(const hebbsim::Params& params, hebbsim::Context& ctx) override {
    signal_ = params.get_string("signal");
    signal_where_ = params.where("signal");
    ctx.reads(signal_, signal_where_);
    names_ = params.get_strings("joints");
    max_speed_ = params.get_doubles("max_speed");
    if (max_speed_.size() != names_.size())
      params.fail("max_speed", "needs one value per joint (" + std::to_string(names_.size()) + ")");
    hold_names_ = params.get_strings("hold");
    hold_angles_ = params.get_doubles("hold_angles");
    if (hold_angles_.size() != hold_names_.size())
      params.fail("hold_angles", "needs one angle per held joint");
    hold_speed_ = params.get_double("hold_speed") * kDeg;
    const hebbsim::World& world = ctx.world();
    auto lookup = [&](const std::string& key, const std::string& name) {
      try {
        return world.joint_index(name);
      } catch (const std::exception& e) {
        params.fail(key, e.what());
      }
    };
    for (const std::string& n : names_) joints_.push_back(lookup("joints", n));
    for (const std::string& n : hold_names_) held_.push_back(lookup("hold", n));
  }

  // The command is published by a later phase (the arbiter): checked once every plugin started.
  void begin_attempt(hebbsim::Context& ctx) override {
    if (checked_) return;
    checked_ = true;
    const hebbsim::Signal& command = ctx.bus().get(signal_);
    if (command.channels.size() != joints_.size())
      throw hebbsim::ConfigError(
          signal_where_, "signal '" + signal_ + "' has " + std::to_string(command.channels.size()) +
                             " channels, but " + std::to_string(joints_.size()) +
                             " joints are to be driven");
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
  hebbsim::Location signal_where_;
  std::vector<std::string> names_, hold_names_;
  std::vector<double> max_speed_, hold_angles_;
  double hold_speed_ = 0;
  std::vector<int> joints_, held_;
  bool checked_ = false;
};

}  // namespace

HEBBSIM_PLUGIN(
    JointVelocity, Actuator, "joint_velocity",
    "drives the arm joints at the velocities of a bus signal (deg/s), clamped to Table II");
