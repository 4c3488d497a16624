#include "rules.hpp"

#include <cmath>
#include <cstdio>
#include <hebbsim/signals.hpp>

namespace hebbsim::arbiters {
namespace {

constexpr double kEps = 1e-12;  // times are multiples of the tick; compare them generously

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", s);
  return text;
}

// The robot acts from the phase's takeover time on (AttemptInfo::takeover_s), once.
class TakeoverRule : public Rule {
 public:
  void begin(Context&) override { fired_ = false; }
  void apply(Context& ctx, Control& control) override {
    const AttemptInfo& a = ctx.attempt();
    if (fired_ || a.takeover_s < 0 || a.time_s + kEps < a.takeover_s) return;
    fired_ = true;
    control.robot = true;
  }

 private:
  bool fired_ = false;
};

// An acting robot is stopped when its stop signal is above 0.5, or it has no command.
class StopRule : public Rule {
 public:
  explicit StopRule(const Sources& s) : s_(s) {}
  void apply(Context& ctx, Control& control) override {
    if (!control.robot || control.stopped) return;
    if (robot_gave_up(ctx, s_)) {
      control.stopped = true;
      control.stopped_at_s = ctx.attempt().time_s;
    }
  }
  static bool robot_gave_up(Context& ctx, const Sources& s) {
    const Signal* command = s.robot.empty() ? nullptr : ctx.bus().find(s.robot);
    const Signal* stop = s.stop.empty() ? nullptr : ctx.bus().find(s.stop);
    return !command || (stop && !stop->values.empty() && stop->values[0] > 0.5);
  }

 private:
  Sources s_;
};

// A person's request (control.request: the device's share-control button) hands control
// to the robot, and a second press back to the teacher (a stopped robot included), in any
// phase. Without a request signal on the bus it does nothing (and annotates nothing).
class ShareControlRule : public Rule {
 public:
  explicit ShareControlRule(std::string request) : request_(std::move(request)) {}
  void begin(Context&) override { handovers_ = 0, was_held_ = false; }
  void apply(Context& ctx, Control& control) override {
    const Signal* request = ctx.bus().find(request_);
    if (!request) return;
    asked_ = true;
    const bool held = !request->values.empty() && request->values[0] > 0.5;
    const bool pressed = held && !was_held_;
    was_held_ = held;
    if (!pressed) return;
    ++handovers_;
    control.robot = !control.robot;
    control.stopped = false;
  }
  void end(Context& ctx, const Control&) override {
    if (asked_) ctx.annotate("handovers", std::to_string(handovers_));
  }

 private:
  std::string request_;
  int handovers_ = 0;
  bool was_held_ = false, asked_ = false;
};

// Shared control for the scripted teacher: in learning phases the robot acts from
// `takeover_s`, and the teacher takes control back for the rest of the attempt when the
// robot stops (its stop signal, or no command) or drifts: the RMS over the joints of the
// robot's command minus the teacher's (the teacher keeps computing its own while the
// robot acts) stays above drift_deg_s for drift_s.
class TakeBackRule : public Rule {
 public:
  TakeBackRule(const Sources& s, double takeover_s, double drift_deg_s, double drift_s)
      : s_(s), takeover_s_(takeover_s), drift_deg_s_(drift_deg_s), drift_s_(drift_s) {}
  void begin(Context&) override {
    taken_back_ = false, drifting_since_ = -1, reason_.clear(), at_ = -1;
  }
  void apply(Context& ctx, Control& control) override {
    const AttemptInfo& a = ctx.attempt();
    if (!a.learn || taken_back_) return;
    if (!control.robot) {
      if (a.time_s + kEps >= takeover_s_) control.robot = true;
      return;
    }
    if (StopRule::robot_gave_up(ctx, s_)) return take_back(control, a.time_s, "stopped");
    const Signal* robot = ctx.bus().find(s_.robot);
    const Signal* teacher = ctx.bus().find(s_.teacher);
    if (!teacher || teacher->values.size() != robot->values.size()) return;
    double sum = 0;
    for (size_t j = 0; j < robot->values.size(); ++j) {
      const double d = robot->values[j] - teacher->values[j];
      sum += d * d;
    }
    const bool drifts = std::sqrt(sum / robot->values.size()) > drift_deg_s_;
    if (!drifts) {
      drifting_since_ = -1;
      return;
    }
    if (drifting_since_ < 0) drifting_since_ = a.time_s;
    if (a.time_s - drifting_since_ + kEps >= drift_s_) take_back(control, a.time_s, "drifted");
  }
  void end(Context& ctx, const Control&) override {
    if (!ctx.attempt().learn) return;
    ctx.annotate("took_back", taken_back_ ? "1" : "0");
    ctx.annotate("took_back_s", taken_back_ ? seconds(at_) : "");
    ctx.annotate("took_back_why", reason_);
  }

 private:
  void take_back(Control& control, double t, const char* why) {
    control.robot = false;
    control.stopped = false;
    taken_back_ = true;
    at_ = t;
    reason_ = why;
  }
  Sources s_;
  double takeover_s_, drift_deg_s_, drift_s_;
  bool taken_back_ = false;
  double drifting_since_ = -1, at_ = -1;
  std::string reason_;
};

// The keys of a rule's map, checked; returns the value of `key` or `fallback`.
class RuleSpec {
 public:
  RuleSpec(const Node& entry, std::vector<std::string> keys) : entry_(entry) {
    if (!entry.is_map()) return;
    keys.push_back("rule");
    for (const auto& [key, value] : entry.entries())
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
        std::string msg = "rule '" + entry.at("rule").text() + "' has no parameter '" + key + "'";
        const std::string near = closest_match(key, keys);
        if (!near.empty()) msg += "; did you mean '" + near + "'?";
        throw ConfigError(entry.key_where(key), msg);
      }
  }
  double number(const std::string& key, double fallback, double min) const {
    const Node* v = entry_.is_map() ? entry_.find(key) : nullptr;
    const double x = v ? v->as_double() : fallback;
    if (!(x >= min) || !std::isfinite(x))
      throw ConfigError(v ? v->where() : entry_.where(),
                        key + " must be a number >= " + seconds(min));
    return x;
  }
  std::string text(const std::string& key, const std::string& fallback) const {
    const Node* v = entry_.is_map() ? entry_.find(key) : nullptr;
    return v ? v->text() : fallback;
  }
  Location where(const std::string& key) const {
    const Node* v = entry_.is_map() ? entry_.find(key) : nullptr;
    return v ? v->where() : entry_.where();
  }

 private:
  const Node& entry_;
};

}  // namespace

std::vector<std::unique_ptr<Rule>> make_rules(const Node& list, const Sources& sources,
                                              Context& ctx) {
  if (!list.is_sequence())
    throw ConfigError(list.where(), "rules must be a list of rule names or {rule: name, ...}");
  const std::vector<std::string> names = {"takeover", "stop", "share_control", "take_back"};
  std::vector<std::unique_ptr<Rule>> rules;
  for (const Node& entry : list.items()) {
    const Node& name_node = entry.is_map() ? entry.at("rule") : entry;
    const std::string& name = name_node.text();
    if (name == "takeover") {
      RuleSpec(entry, {});
      rules.push_back(std::make_unique<TakeoverRule>());
    } else if (name == "stop") {
      RuleSpec(entry, {});
      rules.push_back(std::make_unique<StopRule>(sources));
    } else if (name == "share_control") {
      const RuleSpec spec(entry, {"signal"});
      const std::string request = spec.text("signal", signals::kRequest);
      ctx.reads(request, spec.where("signal"), Need::Optional);
      rules.push_back(std::make_unique<ShareControlRule>(request));
    } else if (name == "take_back") {
      const RuleSpec spec(entry, {"takeover_s", "drift_deg_s", "drift_s"});
      if (sources.robot.empty() || sources.teacher.empty())
        throw ConfigError(name_node.where(), "take_back needs both a teacher and a robot");
      rules.push_back(std::make_unique<TakeBackRule>(sources, spec.number("takeover_s", 4, 0),
                                                     spec.number("drift_deg_s", 5, 0),
                                                     spec.number("drift_s", 0.5, 0)));
    } else {
      std::string msg =
          "unknown rule '" + name + "' (rules: takeover, stop, share_control, take_back)";
      const std::string near = closest_match(name, names);
      if (!near.empty()) msg += "; did you mean '" + near + "'?";
      throw ConfigError(name_node.where(), msg);
    }
  }
  return rules;
}

}  // namespace hebbsim::arbiters
