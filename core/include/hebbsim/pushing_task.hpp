// Object pushing (paper §IV) as a reusable task: a red cube starts at a random place in a
// d x d square and must be pushed to this attempt's target, one of (by default) two green
// areas on the far side of the table. The bundled `object_pushing` plugin is this class as
// it is; a variant that judges differently overrides judge() and registers itself:
//
//   class LeftOnly : public hebbsim::tasks::PushingTask {
//     std::optional<Verdict> judge(const Eigen::Vector3d& cube, int area) const override {...}
//   };
//   HEBBSIM_PLUGIN(LeftOnly, Task, "left_only", "object pushing, success at the left target");
//
// It publishes <instance>.goal (hebbsim/goal.hpp) and <instance>.hypotheses (one channel
// per target), shared as task.goal and task.hypotheses, and reads control.stopped.
#pragma once

#include <Eigen/Core>
#include <hebbsim/plugin.hpp>
#include <hebbsim/task.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hebbsim::tasks {

class HEBBSIM_API PushingTask : public Plugin {
 public:
  PushingTask();
  ~PushingTask() override;
  static std::vector<ParamSpec> parameters();

  void configure(const Params& params, Context& ctx) override;
  void start(Context& ctx) override;
  void begin_attempt(Context& ctx) override;
  void step(Context& ctx) override;
  void end_attempt(bool success, Context& ctx) override;

  struct Verdict {
    bool success = false;
    std::string reason;
  };

  // The cube's centre, upright on the table, is now at `cube`, inside target `area` (or
  // -1: in none). A verdict ends the attempt; nullopt lets it go on. The default: the
  // attempt's target succeeds, any other target fails.
  virtual std::optional<Verdict> judge(const Eigen::Vector3d& cube, int area) const;

 protected:
  const TargetAreas& targets() const;
  int target() const;  // this attempt's target (an index into targets())

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace hebbsim::tasks

namespace hebbsim {
HEBBSIM_CONTRACT_PUSHING_TASK(HEBBSIM_CONTRACT_SIGNATURE)
}
