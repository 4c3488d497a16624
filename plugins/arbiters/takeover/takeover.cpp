// The arbiter of the paper's protocol: who moves the arm. The teacher acts until the
// phase's takeover time; then the robot (the network's command) until it signals stop or
// has no command, after which the arm holds still; a robot stopped for stop_grace_s
// without the task deciding ends the attempt as a failure. It publishes what the actuators
// execute (arm.command) and the control state (control.actor, control.stopped).
//
// The rules run in order each control tick, each changing the control state; more rules
// (handing control back, a person's button) slot into the same list.
#include <cmath>
#include <hebbsim/plugin.hpp>
#include <hebbsim/signals.hpp>
#include <memory>
#include <string>
#include <vector>

namespace hebbsim::arbiters {

// Who acts now, and since when.
struct Control {
  bool robot = false;
  bool stopped = false;
  double robot_from_s = -1, stopped_at_s = -1;
};

// One rule of the arbiter: it looks at the attempt and the bus, and changes the control.
class Rule {
 public:
  virtual ~Rule() = default;
  virtual void apply(Context& ctx, Control& control) = 0;
};

// The robot acts from the phase's takeover time on (AttemptInfo::takeover_s).
class TakeoverRule : public Rule {
 public:
  void apply(Context& ctx, Control& control) override {
    const AttemptInfo& a = ctx.attempt();
    if (!control.robot && a.takeover_s >= 0 && a.time_s + 1e-12 >= a.takeover_s) {
      control.robot = true;
      control.robot_from_s = a.time_s;
    }
  }
};

// An acting robot is stopped when its stop signal is above 0.5, or it has no command.
class StopRule : public Rule {
 public:
  StopRule(std::string robot, std::string stop)
      : robot_(std::move(robot)), stop_(std::move(stop)) {}
  void apply(Context& ctx, Control& control) override {
    if (!control.robot || control.stopped) return;
    const Signal* command = robot_.empty() ? nullptr : ctx.bus().find(robot_);
    const Signal* stop = stop_.empty() ? nullptr : ctx.bus().find(stop_);
    if (!command || (stop && !stop->values.empty() && stop->values[0] > 0.5)) {
      control.stopped = true;
      control.stopped_at_s = ctx.attempt().time_s;
    }
  }

 private:
  std::string robot_, stop_;
};

class Takeover : public Plugin {
 public:
  static std::vector<ParamSpec> parameters() {
    return {
        {"teacher", ParamType::String, signals::kTeacherCommand,
         "the teacher's command (deg/s per joint); '' for none (the arm holds still)"},
        {"robot", ParamType::String, signals::kNetworkCommand,
         "the robot's command, same channels; '' for none (the robot stops at takeover)"},
        {"stop", ParamType::String, signals::kNetworkStop,
         "the robot's stop signal: it stops once this is above 0.5; '' for none"},
        {"output", ParamType::String, signals::kArmCommand, "what the actuators execute"},
        ParamSpec{"stop_grace_s", ParamType::Double, "5",
                  "a robot stopped this long without the task deciding fails the attempt (s)"}
            .at_least(0),
    };
  }

  void configure(const Params& params, Context& ctx) override {
    teacher_ = params.get_string("teacher");
    robot_ = params.get_string("robot");
    stop_ = params.get_string("stop");
    output_ = params.get_string("output");
    grace_s_ = params.get_double("stop_grace_s");
    for (const char* key : {"teacher", "robot", "stop"})
      if (!params.get_string(key).empty()) ctx.reads(params.get_string(key), params.where(key));
    ctx.publishes(output_, params.where("output"));
    ctx.publishes(signals::kActor, {}, {kActorChannel});
    ctx.publishes(signals::kStopped, {}, {kStoppedChannel});
    rules_.push_back(std::make_unique<TakeoverRule>());
    rules_.push_back(std::make_unique<StopRule>(robot_, stop_));
  }

  void start(Context& ctx) override {
    // The command's layout is the teacher's (or the robot's, which has the same).
    const std::string& source = !teacher_.empty() ? teacher_ : robot_;
    Signal command;
    if (!source.empty()) command.channels = ctx.bus().get(source).channels;
    if (!teacher_.empty() && !robot_.empty() &&
        ctx.bus().get(robot_).channels.size() != command.channels.size())
      throw std::runtime_error("arbiter: '" + robot_ + "' and '" + teacher_ +
                               "' have different numbers of channels");
    command.values.assign(command.channels.size(), 0.0);
    ctx.bus().publish(output_, command);
    ctx.bus().publish(signals::kActor, {{kActorChannel}, {signals::kTeacher}});
    ctx.bus().publish(signals::kStopped, {{kStoppedChannel}, {0.0}});
  }

  void begin_attempt(Context& ctx) override {
    control_ = Control{};
    publish_control(ctx);
  }

  void step(Context& ctx) override {
    for (const auto& rule : rules_) rule->apply(ctx, control_);
    std::vector<double> command;
    const Signal* source = nullptr;
    if (!control_.robot)
      source = teacher_.empty() ? nullptr : ctx.bus().find(teacher_);
    else if (!control_.stopped)
      source = ctx.bus().find(robot_);
    if (source)
      command = source->values;
    else
      command.assign(ctx.bus().get(output_).values.size(), 0.0);
    ctx.bus().set(output_, command);
    publish_control(ctx);
    if (control_.stopped && ctx.attempt().time_s - control_.stopped_at_s > grace_s_)
      ctx.end_attempt(false, "robot stopped; the task did not succeed");
  }

  void draw_overlay(Overlay& overlay) const override {
    const Rgba teacher{70 / 255.f, 140 / 255.f, 1, 1}, robot{1, 160 / 255.f, 40 / 255.f, 1};
    if (!control_.robot)
      overlay.badges.push_back({"TEACHER", teacher});
    else
      overlay.badges.push_back({control_.stopped ? "ROBOT (stopped)" : "ROBOT", robot});
  }

 private:
  void publish_control(Context& ctx) {
    ctx.bus().set(signals::kActor, {control_.robot ? signals::kRobot : signals::kTeacher});
    ctx.bus().set(signals::kStopped, {control_.stopped ? 1.0 : 0.0});
  }

  inline static const Channel kActorChannel{"actor", 0, 1, 0, ""};      // 0 teacher, 1 robot
  inline static const Channel kStoppedChannel{"stopped", 0, 1, 0, ""};  // 1 once stopped

  std::string teacher_, robot_, stop_, output_;
  double grace_s_ = 5;
  std::vector<std::unique_ptr<Rule>> rules_;
  Control control_;
};

}  // namespace hebbsim::arbiters

HEBBSIM_PLUGIN(hebbsim::arbiters::Takeover, Arbiter, "takeover",
               "the paper's protocol: the teacher acts until takeover, then the robot until it "
               "stops; publishes arm.command and the control state");
