// Two-button (paper §IV.D.1): a green and a red sphere, static, resting on the table at
// two fixed places; which place holds the green one is random per attempt. Success: a
// pressing link (the palm) touches the green sphere; failure: any part of the robot
// touches the red one, the robot stopped first, or the time limit.
#include <algorithm>
#include <cmath>
#include <hebbsim/goal.hpp>
#include <hebbsim/plugin.hpp>
#include <hebbsim/signals.hpp>
#include <hebbsim/task.hpp>
#include <string>
#include <vector>

namespace hebbsim::tasks {

class TwoButton : public Plugin {
 public:
  static std::vector<ParamSpec> parameters() {
    std::vector<ParamSpec> specs = {
        {"places", ParamType::Any, "{left: [-0.30, -0.25], right: [-0.30, -0.09]}",
         "map name -> [x, y] of the two places the spheres rest at (m); the hypotheses "
         "channel of a place is 1 when the green sphere is there"},
        ParamSpec{"radius", ParamType::Double, "0.03", "sphere radius (m)"}.above(0),
        {"press_links", ParamType::Strings, "[palm]",
         "robot links whose contact with the green sphere counts as a press"},
        ParamSpec{"min_force", ParamType::Double, "0.0",
                  "a press needs at least this normal force (N)"}
            .at_least(0),
        {"choice", ParamType::String, "balanced",
         "where the green sphere goes each attempt: balanced, random, cycle"},
        ParamSpec{"time_limit_s", ParamType::Double, "20",
                  "fail after this long, unless the protocol gives the attempt its own limit"}
            .above(0),
    };
    for (ParamSpec& s : Table::parameters()) specs.push_back(s);
    return specs;
  }

  void configure(const Params& params, Context& ctx) override {
    table_ = Table::read(params);
    radius_ = params.get_double("radius");
    press_links_ = params.get_strings("press_links");
    if (press_links_.empty()) params.fail("press_links", "name at least one link (e.g. palm)");
    min_force_ = params.get_double("min_force");
    time_limit_s_ = params.get_double("time_limit_s");

    const Node& places = params.node("places");
    if (!places.is_map() || places.entries().size() != 2)
      throw ConfigError(places.where(), "places must be a map of exactly two names -> [x, y]");
    for (const auto& [name, value] : places.entries()) {
      Eigen::Vector2d p = read_xy(value, "place '" + name + "'");
      if (!table_.contains(p, radius_))
        throw ConfigError(value.where(), "place '" + name + "': the sphere is not on the table");
      if (!places_.empty() && (p - places_[0]).norm() < 2 * radius_ + kMinGap)
        throw ConfigError(value.where(), "place '" + name + "' is too close to '" +
                                             place_names_[0] + "': the spheres need " +
                                             metres(kMinGap) + " m between them");
      place_names_.push_back(name);
      places_.push_back(p);
    }
    chooser_ = VariantChooser(VariantChooser::parse(params, "choice"), 2);
    ctx.offers_variants(place_names_);

    goal_signal_ = ctx.instance() + ".goal";
    hypotheses_signal_ = ctx.instance() + ".hypotheses";
    ctx.publishes(goal_signal_, {}, Goal::signal().channels);
    ctx.publishes(hypotheses_signal_, params.where("places"), hypotheses(place_names_).channels);
    ctx.shares(goal_signal_, signals::kGoal);
    ctx.shares(hypotheses_signal_, signals::kHypotheses);
    ctx.reads(signals::kStopped, {}, Need::Optional);

    World& world = ctx.edit_world();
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
    ctx.bus().publish(hypotheses_signal_, hypotheses(place_names_));
    ctx.bus().publish(goal_signal_, Goal::signal());
  }

  void begin_attempt(Context& ctx) override {
    ended_ = false;
    World& world = ctx.edit_world();
    if (!ctx.attempt().task_active(ctx.instance())) {  // another task's phase: out of sight
      ended_ = true;
      park(world, {sphere_[kGreen], sphere_[kRed]});
      return;
    }
    green_place_ = chooser_.next(ctx.rng(), allowed_variants(ctx, place_names_));
    world.set_object_pose(sphere_[kGreen], translation(on_table(places_[green_place_])));
    world.set_object_pose(sphere_[kRed], translation(on_table(places_[1 - green_place_])));
    ctx.bus().publish(hypotheses_signal_, hypotheses(place_names_, green_place_));
    std::vector<double> g = Goal::none();
    const Eigen::Vector3d green = on_table(places_[green_place_]);
    const Eigen::Vector3d red = on_table(places_[1 - green_place_]);
    g[Goal::kAction] = Goal::kPress;
    g[Goal::kObject] = sphere_[kGreen];
    g[Goal::kObjectX] = g[Goal::kTargetX] = green.x();
    g[Goal::kObjectY] = g[Goal::kTargetY] = green.y();
    g[Goal::kObjectZ] = g[Goal::kTargetZ] = green.z();
    g[Goal::kObjectSize] = 2 * radius_;
    g[Goal::kTargetHalfX] = g[Goal::kTargetHalfY] = 0;
    g[Goal::kAvoidX] = red.x();
    g[Goal::kAvoidY] = red.y();
    g[Goal::kAvoidZ] = red.z();
    Signal goal = Goal::signal();
    goal.values = g;
    ctx.bus().publish(goal_signal_, goal);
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
    if (robot_stopped(ctx.bus())) return finish(ctx, false, "robot stopped before pressing");
    if (out_of_time(ctx.attempt(), time_limit_s_)) return finish(ctx, false, "time limit");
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
  std::string goal_signal_, hypotheses_signal_;
  int sphere_[2] = {-1, -1};
  int green_place_ = 0;
  bool ended_ = false;
};

}  // namespace hebbsim::tasks

HEBBSIM_PLUGIN(hebbsim::tasks::TwoButton, Task, "two_button",
               "press the palm on the green one of two static spheres, never touch the red one");
