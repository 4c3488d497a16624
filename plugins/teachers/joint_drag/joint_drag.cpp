// A person moving the arm's joints directly (the paper's kinesthetic teaching, §V), from an
// input device: one device axis per joint, a full deflection (or a held key) turning its
// joint at that joint's speed limit (Table II), the others still. The input is smoothed a
// little, as a hand on a device is. `hebbsim teach --joints` puts it in place of the
// experiment's teacher.
#include <algorithm>
#include <cmath>
#include <hebbsim/arm_solver.hpp>
#include <hebbsim/device.hpp>
#include <hebbsim/plugin.hpp>
#include <hebbsim/signals.hpp>

namespace hebbsim::teachers {

class JointDrag : public Plugin {
 public:
  static std::vector<ParamSpec> parameters() {
    std::vector<ParamSpec> specs = {
        {"device", ParamType::String, signals::kDevice, "bus signal of the input device"},
        {"signal", ParamType::String, signals::kTeacherCommand,
         "bus signal of the command: joint velocities (deg/s), one channel per joint"},
        {"axes", ParamType::Strings, "[vx, vy, vz, wx, wy, wz]",
         "the device axis that turns each joint, in the joints' order"},
        ParamSpec{"full_deflection", ParamType::Doubles, "[0.04, 0.04, 0.04, 0.5, 0.5, 0.5]",
                  "per axis (vx ... wz), the device's value at full deflection (m/s, rad/s: "
                  "the device plugin's speed and angular_speed)"}
            .above(0),
        ParamSpec{"smoothing_s", ParamType::Double, "0.15",
                  "time constant of the joints' response to the device (s); 0: none"}
            .at_least(0),
    };
    for (ParamSpec& spec : ArmSolver::joint_parameters()) specs.push_back(spec);
    return specs;
  }

  void configure(const Params& params, Context& ctx) override {
    device_ = params.get_string("device");
    signal_ = params.get_string("signal");
    smoothing_s_ = params.get_double("smoothing_s");
    solver_.configure_joints(params, ctx.world());
    const std::vector<double> full = params.get_doubles("full_deflection");
    if (full.size() != 6) params.fail("full_deflection", "needs one value per axis (6)");
    const std::vector<std::string> axes = params.get_strings("axes");
    if (axes.size() != solver_.joints())
      params.fail("axes", "needs one axis per joint (" + std::to_string(solver_.joints()) + ")");
    const std::vector<Channel> channels = DeviceInput::channels();
    for (const std::string& a : axes) {
      int k = 0;
      while (k < 6 && channels[k].name != a) ++k;
      if (k == 6) params.fail("axes", "'" + a + "' is not a device axis (vx vy vz wx wy wz)");
      axes_.push_back(k);
      full_.push_back(full[k]);
    }
    ctx.reads(device_, params.where("device"));
    ctx.publishes(signal_, ArmSolver::layout_where(params, "signal"), solver_.channels());
  }

  void start(Context& ctx) override {
    ctx.bus().publish(signal_, {solver_.channels(), std::vector<double>(solver_.joints(), 0.0)});
  }

  void begin_attempt(Context&) override { command_.assign(solver_.joints(), 0.0); }

  void step(Context& ctx) override {
    const std::vector<double> in = DeviceInput::from(ctx.bus().get(device_)).values();
    const double dt = 1.0 / ctx.rate_hz();
    const double a = smoothing_s_ > 0 ? 1 - std::exp(-dt / smoothing_s_) : 1.0;
    for (size_t j = 0; j < command_.size(); ++j) {
      const double asked = std::clamp(in[axes_[j]] / full_[j], -1.0, 1.0) * solver_.max_speed()[j];
      command_[j] += a * (asked - command_[j]);
      if (asked == 0 && std::abs(command_[j]) < 0.01 * solver_.max_speed()[j])
        command_[j] = 0;  // let go: still, once below 1 % of its speed
    }
    ctx.bus().set(signal_, command_);
  }

 private:
  std::string device_, signal_;
  double smoothing_s_ = 0.15;
  ArmSolver solver_;             // the joints, their limits and channels (nothing is solved)
  std::vector<int> axes_;        // device channel per joint
  std::vector<double> full_;     // its full deflection
  std::vector<double> command_;  // deg/s
};

}  // namespace hebbsim::teachers

HEBBSIM_PLUGIN(hebbsim::teachers::JointDrag, Teacher, "joint_drag",
               "a person turning the arm's joints from an input device, one axis per joint "
               "(kinesthetic teaching)");
