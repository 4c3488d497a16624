// A person as the teacher: the palm velocity asked on an input device (the `device`
// signal: keyboard, game controller, SpaceNavigator, or a recorded trace) turned into the
// arm's joint velocities through the hand Jacobian (hebbsim/arm_solver.hpp), the palm's
// orientation held as it was when the attempt began — what the paper's teacher did with a
// 6-DOF SpaceNavigator. The input is smoothed a little, as a hand on a device is.
#include <cmath>
#include <hebbsim/arm_solver.hpp>
#include <hebbsim/device.hpp>
#include <hebbsim/plugin.hpp>
#include <hebbsim/signals.hpp>

namespace hebbsim::teachers {

class Manual : public Plugin {
 public:
  static std::vector<ParamSpec> parameters() {
    std::vector<ParamSpec> specs = {
        {"device", ParamType::String, signals::kDevice, "bus signal of the input device"},
        {"signal", ParamType::String, signals::kTeacherCommand,
         "bus signal of the command: joint velocities (deg/s), one channel per joint"},
        {"tool_point", ParamType::Doubles, "[0.07, 0, 0.010]",
         "the point of the hand (palm frame, m) the device steers: the fingertips"},
        ParamSpec{"smoothing_s", ParamType::Double, "0.15",
                  "time constant of the hand's response to the device (s); 0: none"}
            .at_least(0),
    };
    for (ParamSpec& spec : ArmSolver::parameters()) specs.push_back(spec);
    return specs;
  }

  void configure(const Params& params, Context& ctx) override {
    device_ = params.get_string("device");
    signal_ = params.get_string("signal");
    const std::vector<double> tool = params.get_doubles("tool_point");
    if (tool.size() != 3) params.fail("tool_point", "must be [x, y, z] in the palm frame (m)");
    tool_ = {tool[0], tool[1], tool[2]};
    smoothing_s_ = params.get_double("smoothing_s");
    solver_.configure(params, ctx.world());
    ctx.reads(device_, params.where("device"));
    ctx.publishes(signal_, ArmSolver::layout_where(params, "signal"), solver_.channels());
  }

  void start(Context& ctx) override {
    ctx.bus().publish(signal_, {solver_.channels(), std::vector<double>(solver_.joints(), 0.0)});
  }

  void begin_attempt(Context& ctx) override {
    hold_ = ctx.world().hand_pose().linear();
    velocity_.setZero();
  }

  void step(Context& ctx) override {
    const DeviceInput in = DeviceInput::from(ctx.bus().get(device_));
    const double dt = 1.0 / ctx.rate_hz();
    const double a = smoothing_s_ > 0 ? 1 - std::exp(-dt / smoothing_s_) : 1.0;
    velocity_ += a * (in.linear - velocity_);
    if (in.linear.isZero() && velocity_.norm() < 1e-4) velocity_.setZero();  // let go: still
    ctx.bus().set(signal_, velocity_.isZero()
                               ? std::vector<double>(solver_.joints(), 0.0)
                               : solver_.solve(ctx.world(), velocity_, tool_, hold_));
  }

 private:
  std::string device_, signal_;
  Eigen::Vector3d tool_ = Eigen::Vector3d::Zero();
  double smoothing_s_ = 0.15;
  ArmSolver solver_;
  Eigen::Matrix3d hold_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
};

}  // namespace hebbsim::teachers

HEBBSIM_PLUGIN(hebbsim::teachers::Manual, Teacher, "manual",
               "a person on an input device: the palm velocity asked, through the hand Jacobian "
               "to the arm's joint velocities");
