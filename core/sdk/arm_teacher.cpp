#include <hebbsim/arm_teacher.hpp>
#include <hebbsim/signals.hpp>

namespace hebbsim {

std::vector<ParamSpec> ArmTeacherSignals::parameters(const std::vector<ParamSpec>& own) {
  std::vector<ParamSpec> specs = {
      {"signal", ParamType::String, signals::kTeacherCommand,
       "bus signal of the command: joint velocities (deg/s), one channel per joint"},
      {"goal", ParamType::String, signals::kGoal, "bus signal of the goal (hebbsim/goal.hpp)"},
  };
  specs.insert(specs.end(), own.begin(), own.end());
  for (const ParamSpec& spec : ArmSolver::parameters()) specs.push_back(spec);
  return specs;
}

void ArmTeacherSignals::configure(const Params& params, Context& ctx) {
  signal_ = params.get_string("signal");
  goal_ = params.get_string("goal");
  solver_.configure(params, ctx.world());
  // The command's layout is the joints': a reader that maps it otherwise is refused there.
  ctx.publishes(signal_, ArmSolver::layout_where(params, "signal"), solver_.channels());
  phase_ = ctx.instance() + ".phase";  // one per teacher: two teachers do not collide
  ctx.publishes(phase_);
  ctx.reads(goal_, params.where("goal"));
}

void ArmTeacherSignals::start(Context& ctx) const {
  ctx.bus().publish(signal_, {solver_.channels(), std::vector<double>(solver_.joints(), 0.0)});
  Signal phase;
  phase.channels.push_back({"phase", 0, 4, 0, ""});
  phase.values = {0};
  ctx.bus().publish(phase_, phase);
}

void ArmTeacherSignals::set(Context& ctx, const std::vector<double>& command, int phase) const {
  ctx.bus().set(signal_, command);
  ctx.bus().set(phase_, {static_cast<double>(phase)});
}

std::array<double, 2> read_range(const Params& params, const std::string& name) {
  const std::vector<double> v = params.get_doubles(name);
  if (v.size() != 2 || !(v[1] >= v[0]))
    params.fail(name, "must be [min, max] with 0 <= min <= max");
  return {v[0], v[1]};
}

}  // namespace hebbsim
