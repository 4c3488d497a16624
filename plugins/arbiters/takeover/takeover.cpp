// The arbiter: who moves the arm. It publishes what the actuators execute (arm.command —
// the teacher's command, the robot's, or stillness) and the control state (control.actor,
// control.stopped), from a list of rules applied in order at every control tick (rules.hpp).
// The default list is the paper's protocol: the teacher acts until the phase's takeover
// time, then the robot until it signals stop; a robot stopped for stop_grace_s without the
// task deciding ends the attempt as a failure.
#include <hebbsim/arm_layout.hpp>
#include <hebbsim/plugin.hpp>
#include <hebbsim/signals.hpp>
#include <memory>
#include <string>
#include <vector>

#include "rules.hpp"

namespace hebbsim::arbiters {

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
        {"rules", ParamType::Any, "[takeover, share_control, stop]",
         "who acts when, applied in this order every control tick: takeover (the robot from "
         "the phase's takeover_s), share_control (a person's request, control.request, hands "
         "control to the robot and back; nothing without one: {rule: share_control, signal: "
         "control.request}), stop (an acting robot stops on its stop signal), take_back (in "
         "learning phases the robot acts from takeover_s and the teacher takes control back "
         "when it stops or drifts: {rule: take_back, takeover_s: 4, drift_deg_s: 5, drift_s: "
         "0.5})"},
    };
  }

  void configure(const Params& params, Context& ctx) override {
    signals_.teacher = params.get_string("teacher");
    signals_.robot = params.get_string("robot");
    signals_.stop = params.get_string("stop");
    output_ = params.get_string("output");
    grace_s_ = params.get_double("stop_grace_s");
    // In a world with an arm, every command it passes is the arm's: its channels are the
    // arm's joints in their order (a teacher or network of another layout is refused).
    if (ctx.has_world()) layout_ = arm_channels(ctx.world());
    for (const char* key : {"teacher", "robot"})
      if (!params.get_string(key).empty())
        ctx.reads(params.get_string(key), params.where(key), Need::Required, layout_);
    if (!signals_.stop.empty()) ctx.reads(signals_.stop, params.where("stop"));
    ctx.publishes(output_, params.where("output"), layout_);
    ctx.publishes(signals::kActor, {}, {kActorChannel});
    ctx.publishes(signals::kStopped, {}, {kStoppedChannel});
    rules_ = make_rules(params.node("rules"), signals_, ctx);
  }

  void start(Context& ctx) override {
    // The command's layout is the arm's, or else the teacher's (or the robot's).
    const std::string& source = !signals_.teacher.empty() ? signals_.teacher : signals_.robot;
    Signal command;
    command.channels = layout_;
    if (layout_.empty() && !source.empty()) command.channels = ctx.bus().get(source).channels;
    if (!signals_.teacher.empty() && !signals_.robot.empty() &&
        ctx.bus().get(signals_.robot).channels.size() != command.channels.size())
      throw std::runtime_error("arbiter: '" + signals_.robot + "' and '" + signals_.teacher +
                               "' have different numbers of channels");
    command.values.assign(command.channels.size(), 0.0);
    ctx.bus().publish(output_, command);
    ctx.bus().publish(signals::kActor, {{kActorChannel}, {signals::kTeacher}});
    ctx.bus().publish(signals::kStopped, {{kStoppedChannel}, {0.0}});
  }

  // Every attempt starts with the arm still: nothing of the last attempt's command survives.
  void begin_attempt(Context& ctx) override {
    control_ = Control{};
    for (const auto& rule : rules_) rule->begin(ctx);
    ctx.bus().set(output_, std::vector<double>(ctx.bus().get(output_).values.size(), 0.0));
    publish_control(ctx);
  }

  void step(Context& ctx) override {
    for (const auto& rule : rules_) rule->apply(ctx, control_);
    const Signal* source = nullptr;
    if (!control_.robot)
      source = signals_.teacher.empty() ? nullptr : ctx.bus().find(signals_.teacher);
    else if (!control_.stopped)
      source = ctx.bus().find(signals_.robot);
    ctx.bus().set(output_, source ? source->values
                                  : std::vector<double>(ctx.bus().get(output_).values.size(), 0.0));
    publish_control(ctx);
    if (control_.stopped && ctx.attempt().time_s - control_.stopped_at_s > grace_s_)
      ctx.end_attempt(false, "robot stopped; the task did not succeed");
  }

  void end_attempt(bool, Context& ctx) override {
    for (const auto& rule : rules_) rule->end(ctx, control_);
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

  Sources signals_;
  std::vector<Channel> layout_;  // the arm's command channels; empty without an arm
  std::string output_;
  double grace_s_ = 5;
  std::vector<std::unique_ptr<Rule>> rules_;
  Control control_;
};

}  // namespace hebbsim::arbiters

HEBBSIM_PLUGIN(hebbsim::arbiters::Takeover, Arbiter, "takeover",
               "who moves the arm: the teacher until takeover, then the robot until it stops, "
               "with rules for shared control; publishes arm.command and the control state");
