// The arm and neck encoders of the paper (Table I): 6 arm joints and 2 neck joints, in
// degrees, with the table's ranges and population sizes as channel metadata; `joints`
// publishes only some of them (e.g. the neck alone: what the head's tracking tells).
#include <cmath>
#include <hebbsim/arm_layout.hpp>
#include <hebbsim/plugin.hpp>
#include <string>
#include <vector>

namespace {

struct Encoder {
  const char* joint;
  double min_deg, max_deg;
};

// Table I; 35 neurons each.
constexpr Encoder kEncoders[] = {
    {"shoulder_pitch", -100, 15}, {"shoulder_roll", -5, 166}, {"elbow", 10, 111},
    {"wrist_prosup", -95, 95},    {"wrist_pitch", -95, 5},    {"wrist_yaw", -25, 45},
    {"neck_pitch", -65, -20},     {"neck_yaw", -5, 40},
};
constexpr int kNeurons = 35;
constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

class JointEncoders : public hebbsim::Plugin {
 public:
  static std::vector<hebbsim::ParamSpec> parameters() {
    return {{"signal", hebbsim::ParamType::String, "encoders", "bus signal to publish on"},
            {"joints", hebbsim::ParamType::Strings, "[arm, neck_pitch, neck_yaw]",
             "which of Table I's encoders to publish, in this order; `arm`: the arm's "
             "commanded joints in their order (the scene's robot.command)"}};
  }

  void configure(const hebbsim::Params& params, hebbsim::Context& ctx) override {
    signal_ = params.get_string("signal");
    const std::vector<std::string> names =
        hebbsim::with_arm(params.get_strings("joints"), ctx.world());
    if (names.empty()) params.fail("joints", "joints must name at least one encoder");
    for (const std::string& name : names) {
      const Encoder* e = nullptr;
      for (const Encoder& k : kEncoders)
        if (name == k.joint) e = &k;
      if (!e) {
        std::string known;
        for (const Encoder& k : kEncoders)
          known += std::string(known.empty() ? "" : ", ") + k.joint;
        params.fail("joints", "'" + name + "' is not one of Table I's encoders (" + known + ")");
      }
      for (const hebbsim::Channel& c : channels_)
        if (c.name == name) params.fail("joints", "'" + name + "' is named twice");
      joints_.push_back(ctx.world().joint_index(e->joint));
      channels_.push_back({e->joint, e->min_deg, e->max_deg, kNeurons, "deg"});
    }
    ctx.publishes(signal_, params.where("signal"), channels_);
  }

  void start(hebbsim::Context& ctx) override {
    ctx.bus().publish(signal_, {channels_, read(ctx.world())});
  }

  void step(hebbsim::Context& ctx) override { ctx.bus().set(signal_, read(ctx.world())); }

 private:
  std::vector<double> read(const hebbsim::World& world) const {
    std::vector<double> degrees;
    degrees.reserve(joints_.size());
    for (int joint : joints_) degrees.push_back(world.joint_angle(joint) * kDegPerRad);
    return degrees;
  }

  std::string signal_ = "encoders";
  std::vector<int> joints_;
  std::vector<hebbsim::Channel> channels_;
};

}  // namespace

HEBBSIM_PLUGIN(JointEncoders, Sensor, "joint_encoders",
               "the 6 arm and 2 neck joint angles in degrees (Table I ranges and neurons)");
