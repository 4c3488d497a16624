// Actuator: a person's hand that takes the task's object and carries it, slowly and in a
// straight line, to the centre of the task's target (the paper's cup following, §V and
// Fig. 19: "the teacher started the test, then grabbed the cup and slowly moved it to the
// final point"). Kinematic: the object is placed, at rest and upright, every control step;
// the robot's hand may strike it within a control period, but it is put back on its path
// at the next step. It carries only in phases that do not learn, from after_s on (by
// default, the phase's takeover), and holds it at the target.
#include <algorithm>
#include <cmath>
#include <hebbsim/goal.hpp>
#include <hebbsim/plugin.hpp>
#include <hebbsim/signals.hpp>

namespace {

using namespace hebbsim;

class Carry : public Plugin {
 public:
  static std::vector<ParamSpec> parameters() {
    return {
        {"goal", ParamType::String, signals::kGoal,
         "the task's goal signal (hebbsim/goal.hpp): the object to carry and its target"},
        ParamSpec{"speed", ParamType::Double, "0.01", "m/s along the path"}.in(1e-4, 0.5),
        {"after_s", ParamType::Double, "-1",
         "seconds into the attempt the hand takes the object; < 0: at the phase's takeover"},
    };
  }

  void configure(const Params& params, Context& ctx) override {
    goal_ = params.get_string("goal");
    ctx.reads(goal_, params.where("goal"));
    speed_ = params.get_double("speed");
    after_s_ = params.get_double("after_s");
    ctx.world();  // a carry needs a world: a located error now, not at the first step
  }

  void begin_attempt(Context& ctx) override {
    const AttemptInfo& attempt = ctx.attempt();
    from_s_ = after_s_ >= 0 ? after_s_ : attempt.takeover_s;
    on_ = !attempt.learn && from_s_ >= 0;
    started_ = false;
  }

  void step(Context& ctx) override {
    const double since = ctx.attempt().time_s - from_s_;
    if (!on_ || since < 0) return;
    const Signal& goal = ctx.bus().get(goal_);
    World& world = ctx.edit_world();
    if (!started_) {
      const double id = goal.values[Goal::kObject];
      if (!std::isfinite(id)) return;  // no goal yet (or none: a task without an object)
      started_ = true;
      object_ = static_cast<int>(id);
      from_ = world.object_pose(object_).translation();
      const double z = goal.values[Goal::kTargetZ];
      to_ = {goal.values[Goal::kTargetX], goal.values[Goal::kTargetY],
             std::isfinite(z) ? z : from_.z()};
    }
    const double length = (to_ - from_).norm();
    const double travelled = std::min(speed_ * since, length);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() =
        length > 0 ? Eigen::Vector3d(from_ + (to_ - from_) * (travelled / length)) : from_;
    world.set_object_pose(object_, pose);
  }

 private:
  std::string goal_;
  double speed_ = 0, after_s_ = -1, from_s_ = -1;
  bool on_ = false, started_ = false;
  int object_ = -1;
  Eigen::Vector3d from_ = Eigen::Vector3d::Zero(), to_ = Eigen::Vector3d::Zero();
};

}  // namespace

HEBBSIM_PLUGIN(Carry, Actuator, "carry",
               "a person's hand carries the task's object slowly to its target (cup following)");
