// What every teacher of the arm shares: it publishes joint velocities on `signal` (the
// ArmSolver's channels: the arm's joints, ranges and neurons as the scene declares them) and
// its stage on INSTANCE.phase, and reads the task's goal (hebbsim/goal.hpp). The scripted and
// the kinesthetic teachers each hold one.
#pragma once

#include <array>
#include <hebbsim/arm_solver.hpp>
#include <hebbsim/export.hpp>
#include <hebbsim/plugin.hpp>
#include <string>
#include <vector>

namespace hebbsim {

class HEBBSIM_API ArmTeacherSignals {
 public:
  // `signal` and `goal`, then the teacher's `own` parameters, then the ArmSolver's.
  static std::vector<ParamSpec> parameters(const std::vector<ParamSpec>& own);
  // Reads them (errors at the offending key) and declares the signals.
  void configure(const Params& params, Context& ctx);
  // A still command and phase 0, before the first attempt.
  void start(Context& ctx) const;
  // This tick's goal; null when no task publishes one.
  const Signal* goal(Context& ctx) const { return ctx.bus().find(goal_); }
  // This tick's command (deg/s, one value per joint) and phase.
  void set(Context& ctx, const std::vector<double>& command, int phase) const;
  const ArmSolver& solver() const { return solver_; }

 private:
  std::string signal_, goal_, phase_;
  ArmSolver solver_;
};

// A [min, max] parameter with min <= max (errors at the key).
HEBBSIM_API std::array<double, 2> read_range(const Params& params, const std::string& name);

}  // namespace hebbsim
