// Two-button (paper §IV.D.1): a green and a red sphere, static, resting on the table at
// two fixed places; which place holds the green one is random per attempt. Success: a
// pressing link (the palm) touches the green sphere; failure: any part of the robot
// touches the red one, the robot stopped first, or the time limit.
#include "../common/task_common.hpp"

#include <hebbsim/plugin.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace hebbsim::tasks {

class TwoButton : public Plugin {
 public:
  static std::vector<ParamSpec> parameters() {
    std::vector<ParamSpec> specs = {
        {"places", ParamType::Any, "{left: [-0.30, -0.25], right: [-0.30, -0.09]}",
         "map name -> [x, y] of the two places the spheres rest at (m); the task.hypotheses "
         "channel of a place is 1 when the green sphere is there"},
        {"radius", ParamType::Double, "0.03", "sphere radius (m)"},
        {"press_links", ParamType::Strings, "[palm]",
         "robot links whose contact with the green sphere counts as a press"},
        {"min_force", ParamType::Double, "0.0", "a press needs at least this normal force (N)"},
        {"choice", ParamType::String, "balanced",
         "where the green sphere goes each attempt: balanced, random, cycle"},
        {"time_limit_s", ParamType::Double, "20",
         "fail after this long, unless the protocol gives the attempt its own limit"},
    };
    for (ParamSpec& s : table_parameters()) specs.push_back(s);
    return specs;
  }

  void configure(const Params& params, Context& ctx) override {
    table_ = read_table(params);
    radius_ = params.get_double("radius");
    if (!(radius_ > 0)) params.fail("radius", "must be > 0");
    press_links_ = params.get_strings("press_links");
    if (press_links_.empty()) params.fail("press_links", "name at least one link (e.g. palm)");
    min_force_ = params.get_double("min_force");
    if (!(min_force_ >= 0)) params.fail("min_force", "must be >= 0");
    time_limit_s_ = params.get_double("time_limit_s");
    if (!(time_limit_s_ > 0)) params.fail("time_limit_s", "must be > 0");

    const Node& places = params.node("places");
    if (!places.is_map() || places.entries().size() != 2)
      throw ConfigError(places.where(), "places must be a map of exactly two names -> [x, y]");
    for (const auto& [name, value] : places.entries()) {
      Eigen::Vector2d p = read_xy(value, "place '" + name + "'");
      if (!table_.contains(p, radius_))
        throw ConfigError(value.where(), "place '" + name + "': the sphere is not on the table");
      if (!places_.empty() && (p - places_[0]).norm() < 2 * radius_ + kMinGap)
        throw ConfigError(value.where(), "place '" + name + "' is too close to '" + place_names_[0] +
                                             "': the spheres need " + metres(kMinGap) +
                                             " m between them");
      place_names_.push_back(name);
      places_.push_back(p);
    }
    chooser_ = VariantChooser(VariantChooser::parse(params, "choice"), 2);

    World& world = ctx.world();
    for (int colour = 0; colour < 2; ++colour) {
      ObjectSpec sphere;
      sphere.name = ctx.instance() + (colour == kGreen ? ".green" : ".red");
      sphere.shape = Shape::Sphere;
      sphere.size = Eigen::Vector3d::Constant(radius_);
      sphere.rgba = colour == kGreen ? Rgba{0, 0.8f, 0, 1} : Rgba{1, 0, 0, 1};
      sphere.fixed = true;
      sphere.pose = translation(on_table(places_[colour]));
      sphere_[colour] = world.add_object(sphere);
    }
  }

  void start(Context& ctx) override {
    ctx.bus().publish(signals::kHypotheses, make_hypotheses(place_names_));
    ctx.bus().publish(goal::kSignal, goal::make_signal());
  }

  void begin_attempt(Context& ctx) override {
    ended_ = false;
    if (!ctx.attempt().task_active(ctx.instance())) {  // another task's phase: out of sight
      ended_ = true;
      for (int s : sphere_) ctx.world().set_object_pose(s, parked(s));
      return;
    }
    green_place_ = chooser_.next(ctx.rng());
    ctx.world().set_object_pose(sphere_[kGreen], translation(on_table(places_[green_place_])));
    ctx.world().set_object_pose(sphere_[kRed], translation(on_table(places_[1 - green_place_])));
    Signal hypotheses = make_hypotheses(place_names_);
    hypotheses.values = one_hot(green_place_, 2);
    ctx.bus().publish(signals::kHypotheses, hypotheses);
    std::vector<double> g(goal::kCount, std::nan(""));
    const Eigen::Vector3d green = on_table(places_[green_place_]);
    const Eigen::Vector3d red = on_table(places_[1 - green_place_]);
    g[goal::kAction] = goal::kPress;
    g[goal::kObject] = sphere_[kGreen];
    g[goal::kObjectX] = g[goal::kTargetX] = green.x();
    g[goal::kObjectY] = g[goal::kTargetY] = green.y();
    g[goal::kObjectZ] = g[goal::kTargetZ] = green.z();
    g[goal::kObjectSize] = 2 * radius_;
    g[goal::kTargetHalfX] = g[goal::kTargetHalfY] = 0;
    g[goal::kAvoidX] = red.x();
    g[goal::kAvoidY] = red.y();
    g[goal::kAvoidZ] = red.z();
    Signal goal_signal = goal::make_signal();
    goal_signal.values = g;
    ctx.bus().publish(goal::kSignal, goal_signal);
    ctx.annotate("task", "two_button");
    ctx.annotate("target", place_names_[green_place_]);
  }

  void step(Context& ctx) override {
    if (ended_) return;
    bool pressed = false, touched_red = false;
    std::string red_link;
    for (const Contact& c : ctx.world().contacts()) {
      if (c.link == "table") continue;
      if (c.object == sphere_[kRed]) {
        touched_red = true;
        red_link = c.link;
      }
      if (c.object == sphere_[kGreen] && c.force >= min_force_ &&
          std::find(press_links_.begin(), press_links_.end(), c.link) != press_links_.end())
        pressed = true;
    }
    // Touching both in one tick: the red one counts; a press must be clean.
    if (touched_red) return finish(ctx, false, "touched the red sphere with " + red_link);
    if (pressed) return finish(ctx, true, "pressed the green sphere");
    const AttemptInfo& attempt = ctx.attempt();
    if (attempt.stopped) return finish(ctx, false, "robot stopped before pressing");
    const double limit = attempt.time_limit_s > 0 ? attempt.time_limit_s : time_limit_s_;
    if (attempt.time_s >= limit - 1e-9) return finish(ctx, false, "time limit");
  }

 private:
  static constexpr int kGreen = 0, kRed = 1;
  static constexpr double kMinGap = 0.04;  // room for the hand between the spheres

  Eigen::Vector3d on_table(const Eigen::Vector2d& xy) const {
    return {xy.x(), xy.y(), table_.top_z + radius_};
  }
  void finish(Context& ctx, bool success, const std::string& reason) {
    ended_ = true;
    ctx.end_attempt(success, reason);
  }

  Table table_;
  double radius_ = 0, min_force_ = 0, time_limit_s_ = 0;
  std::vector<std::string> press_links_;
  std::vector<std::string> place_names_;
  std::vector<Eigen::Vector2d> places_;
  VariantChooser chooser_{VariantChooser::Mode::Balanced, 2};
  int sphere_[2] = {-1, -1};
  int green_place_ = 0;
  bool ended_ = false;
};

}  // namespace hebbsim::tasks

HEBBSIM_PLUGIN(hebbsim::tasks::TwoButton, Task, "two_button",
               "press the palm on the green one of two static spheres, never touch the red one")
