// The paper's cup task (§V): a red cup stands at one of two points on the table and must
// be moved to one of two targets to the right (as the robot sees it, +y: the left palm
// sweeps it towards the midline; the starts clear of the resting hand, everything within
// the left arm's reach at the cup's height) — four tasks, each with its own hypothesis
// channel, one of them per attempt. Built from the SDK's task pieces like
// object pushing, and judged as it is: success when the cup's centre first enters this
// attempt's target area, the cup upright on the table; failure in another target, off the
// table, at rest after the robot stopped, or at the time limit. Its goal is a push of the
// cup (hebbsim/goal.hpp), so the scripted teacher can show it.
//
// Cup following (§V's second test, Fig. 19), with judge: follow: in a phase that does not
// learn, someone else moves the cup from follow_after_s on (the carry actuator: a person's
// hand), and the result is how the palm follows, not where the cup ends: the palm's gap to
// the cup's side while it is carried and at the end, its lag behind the cup along the path,
// and success when both gaps (the mean while carried, the last) are at most follow_within.
// A hand that replays its demonstration to the final point ends beside the cup too, but
// runs ahead of it while it is carried: the gap while carried is what tells them apart.
#include <algorithm>
#include <cmath>
#include <hebbsim/goal.hpp>
#include <hebbsim/plugin.hpp>
#include <hebbsim/signals.hpp>
#include <hebbsim/task.hpp>
#include <string>
#include <vector>

namespace {

using namespace hebbsim;
using namespace hebbsim::tasks;

class CupMoving : public Plugin {
 public:
  static std::vector<ParamSpec> parameters() {
    std::vector<ParamSpec> specs = {
        {"starts", ParamType::Any, "{near: [-0.215, -0.24], far: [-0.30, -0.24]}",
         "map name -> [x, y] of each point the cup starts at (m)"},
        ParamSpec{"d", ParamType::Double, "0.01",
                  "side of the square around a start point the cup's centre is placed in (m): "
                  "a person never puts it down twice at the same place"}
            .at_least(0),
        {"targets", ParamType::Any, "{near: [-0.215, -0.08], far: [-0.30, -0.08]}",
         "map name -> [x, y] centre of each target (m)"},
        ParamSpec{"target_size", ParamType::Doubles, "[0.07, 0.07]",
                  "extent [along x, along y] of each target area (m): success when the cup's "
                  "centre is inside it"}
            .above(0),
        ParamSpec{"cup_radius", ParamType::Double, "0.03", "m"}.in(0.01, 0.1),
        ParamSpec{"cup_height", ParamType::Double, "0.07", "m"}.in(0.02, 0.3),
        ParamSpec{"cup_mass", ParamType::Double, "0.15", "kg"}.in(0.01, 2),
        ParamSpec{"cup_friction", ParamType::Double, "0.5", "friction coefficient"}.at_least(0),
        {"choice", ParamType::String, "balanced",
         "which task (start x target) each attempt: balanced (each once per block of four, "
         "shuffled), random, cycle"},
        ParamSpec{"time_limit_s", ParamType::Double, "30",
                  "fail after this long, unless the protocol gives the attempt its own limit"}
            .above(0),
        ParamSpec{"rest_speed", ParamType::Double, "0.005",
                  "after a stop, the cup is at rest below this speed (m/s) ..."}
            .at_least(0),
        ParamSpec{"rest_time_s", ParamType::Double, "0.3", "... held this long (s)"}.at_least(0),
        {"judge", ParamType::String, "place",
         "place: success when the cup is in the target; follow (cup following): in phases "
         "that do not learn, by how the palm follows the cup someone else moves"},
        {"follow_after_s", ParamType::Double, "-1",
         "follow: seconds into the attempt the measurement starts; < 0: at the phase's "
         "takeover"},
        ParamSpec{"follow_within", ParamType::Double, "0.05",
                  "follow: success when the palm stays (on average, while the cup is carried) "
                  "and ends at most this far from the cup's side (m, horizontal)"}
            .above(0),
        {"park_at", ParamType::Doubles, "[0.6, 0.3, -0.56]",
         "where the cup stands in phases that do not run this task: on the floor behind the "
         "robot, away from the pushing cube (m; z = the floor's height + half the cup)"},
    };
    for (ParamSpec& s : Table::parameters()) specs.push_back(s);
    return specs;
  }

  void configure(const Params& params, Context& ctx) override {
    table_ = Table::read(params);
    radius_ = params.get_double("cup_radius");
    height_ = params.get_double("cup_height");
    const double d = params.get_double("d");
    const Node& starts = params.node("starts");
    if (!starts.is_map() || starts.entries().empty())
      params.fail("starts", "starts must be a map name -> [x, y] with at least one entry");
    for (const auto& [name, value] : starts.entries()) {
      const StartSquare square{read_xy(value, "start '" + name + "'"), d};
      if (!table_.contains(square.center, d / 2 + radius_))
        throw ConfigError(value.where(),
                          "start '" + name + "' (with the cup and d) is not on the table");
      for (size_t i = 0; i < starts_.size(); ++i)
        if ((square.center - starts_[i].center).cwiseAbs().maxCoeff() < d + 2 * radius_)
          throw ConfigError(value.where(), "start '" + name + "' is too close to start '" +
                                               start_names_[i] + "': the cups would touch");
      start_names_.push_back(name);
      starts_.push_back(square);
    }
    const Eigen::Vector2d half = read_xy(params.node("target_size"), "target_size") / 2;
    const Node& targets = params.node("targets");
    targets_ = TargetAreas(targets, half, table_);
    for (int t = 0; t < targets_.size(); ++t)
      for (size_t s = 0; s < starts_.size(); ++s)
        if (starts_[s].overlaps(targets_.center(t), half))
          throw ConfigError(
              targets.entries()[t].second.where(),
              "target '" + targets_.name(t) + "' overlaps start '" + start_names_[s] + "'");
    for (const std::string& s : start_names_)
      for (const std::string& t : targets_.names()) tasks_.push_back(s + "_to_" + t);
    chooser_ =
        VariantChooser(VariantChooser::parse(params, "choice"), static_cast<int>(tasks_.size()));
    ctx.offers_variants(tasks_);
    time_limit_s_ = params.get_double("time_limit_s");
    rest_ = RestDetector(params.get_double("rest_speed"), params.get_double("rest_time_s"));
    rest_time_s_ = params.get_double("rest_time_s");
    const std::string judge = params.get_string("judge");
    if (judge != "place" && judge != "follow")
      params.fail("judge", "judge must be place or follow, not '" + judge + "'");
    follow_ = judge == "follow";
    follow_after_s_ = params.get_double("follow_after_s");
    follow_within_ = params.get_double("follow_within");
    const std::vector<double> park = params.get_doubles("park_at");
    if (park.size() != 3) params.fail("park_at", "must be [x, y, z] (m)");
    park_ = translation({park[0], park[1], park[2]});

    goal_signal_ = ctx.instance() + ".goal";
    hypotheses_signal_ = ctx.instance() + ".hypotheses";
    ctx.publishes(goal_signal_, {}, Goal::signal().channels);
    ctx.publishes(hypotheses_signal_, params.where("targets"), hypotheses(tasks_).channels);
    ctx.shares(goal_signal_, signals::kGoal);
    ctx.shares(hypotheses_signal_, signals::kHypotheses);
    ctx.reads(signals::kStopped, {}, Need::Optional);

    World& world = ctx.edit_world();
    ObjectSpec cup;
    cup.name = ctx.instance() + ".cup";
    cup.shape = Shape::Cylinder;
    cup.size = {radius_, radius_, height_};
    cup.rgba = {0.85f, 0.05f, 0.05f, 1};
    cup.mass = params.get_double("cup_mass");
    cup.friction = params.get_double("cup_friction");
    cup.pose = translation(on_table(starts_[0].center));
    cup_ = world.add_object(cup);
    markers_ = targets_.add_markers(world, ctx.instance() + ".target.", table_);
  }

  void start(Context& ctx) override {
    ctx.bus().publish(hypotheses_signal_, hypotheses(tasks_));
    ctx.bus().publish(goal_signal_, Goal::signal());
  }

  void begin_attempt(Context& ctx) override {
    ended_ = false;
    World& world = ctx.edit_world();
    if (!ctx.attempt().task_active(ctx.instance())) {  // another task's phase: out of sight
      ended_ = true;
      world.set_object_pose(cup_, park_);  // it has mass: it must stand on something
      park(world, markers_);
      return;
    }
    task_ = chooser_.next(ctx.rng(), allowed_variants(ctx, tasks_));
    const int start = task_ / targets_.size();
    target_ = task_ % targets_.size();
    start_xy_ = starts_[start].sample(ctx.rng());
    world.set_object_pose(cup_, translation(on_table(start_xy_)));
    for (size_t i = 0; i < markers_.size(); ++i)
      world.set_object_pose(markers_[i], targets_.marker_pose(static_cast<int>(i), table_));
    rest_.reset(on_table(start_xy_));
    const AttemptInfo& attempt = ctx.attempt();
    following_ = Following{};
    following_.from_s = follow_after_s_ >= 0 ? follow_after_s_ : attempt.takeover_s;
    following_.on = follow_ && !attempt.learn && following_.from_s >= 0;
    if (follow_)  // the columns from the first attempt on (attempts.csv's header is fixed)
      for (const char* column :
           {"follow_gap_carried_m", "follow_gap_carried_max_m", "follow_gap_end_m", "follow_lag_s",
            "follow_cup_moved_m", "follow_palm_moved_m"})
        ctx.annotate(column, "");
    ctx.bus().publish(hypotheses_signal_, hypotheses(tasks_, task_));
    ctx.bus().publish(goal_signal_, Goal::signal());
    ctx.bus().set(goal_signal_, goal(on_table(start_xy_)));
    ctx.annotate("task", "cup_moving");
    ctx.annotate("cup_task", tasks_[task_]);
    ctx.annotate("start", start_names_[start]);
    ctx.annotate("target", targets_.name(target_));
    ctx.annotate("start_x", metres(start_xy_.x()));
    ctx.annotate("start_y", metres(start_xy_.y()));
  }

  void step(Context& ctx) override {
    if (ended_) return;
    if (following_.on) return follow(ctx);
    const Eigen::Isometry3d pose = ctx.world().object_pose(cup_);
    const Eigen::Vector3d p = pose.translation();
    ctx.bus().set(goal_signal_, goal(p));
    const AttemptInfo& attempt = ctx.attempt();
    const bool at_rest = rest_.update(p, 1.0 / ctx.rate_hz());
    if (p.z() < table_.top_z || !table_.contains(p.head<2>()))
      return finish(ctx, p, false, "cup off the table");
    // Standing on the table (its axis within 30 deg of vertical: not tipped over, which the
    // height alone does not tell for a cup as wide as it is high; its centre within a
    // quarter of its height of where it stands: not lifted): judged where it is.
    const bool upright = pose.linear().col(2).z() > std::cos(M_PI / 6);
    if (upright && std::abs(p.z() - on_table(p.head<2>()).z()) < height_ / 4) {
      if (const int area = targets_.area_of(p.head<2>()); area >= 0)
        return area == target_
                   ? finish(ctx, p, true, "cup in target " + targets_.name(area))
                   : finish(ctx, p, false, "cup in wrong target " + targets_.name(area));
    }
    if (robot_stopped(ctx.bus()) && at_rest)
      return finish(ctx, p, false, "robot stopped, cup at rest outside the target");
    if (out_of_time(attempt, time_limit_s_)) return finish(ctx, p, false, "time limit");
  }

  void end_attempt(bool /*success*/, Context& ctx) override {
    // Ended by someone else (the protocol's limit, a stopped robot): still say where it was.
    if (ended_) return;
    annotate(ctx, ctx.world().object_pose(cup_).translation());
  }

 private:
  // Where the cup ended (and, when following, how the palm followed), then the verdict.
  void finish(Context& ctx, const Eigen::Vector3d& p, bool success, const std::string& reason) {
    annotate(ctx, p);
    ended_ = true;
    ctx.end_attempt(success, reason);
  }
  void annotate(Context& ctx, const Eigen::Vector3d& p) const {
    annotate_end(ctx, p);
    if (following_.on) annotate_following(ctx);
  }

  // What cup following measures, from follow_after_s on.
  struct Following {
    bool on = false, started = false;
    double from_s = -1;
    Eigen::Vector2d cup0 = Eigen::Vector2d::Zero(), palm0 = Eigen::Vector2d::Zero();
    Eigen::Vector2d along = Eigen::Vector2d::Zero();  // unit vector, the cup to its target
    std::vector<double> cup_along, palm_along;        // per step, from cup0 along the path
    double gap = 0, carried_gap_sum = 0, carried_gap_max = 0;
    int carried_steps = 0, still_steps = 0;  // still: since the cup last moved
  };

  void follow(Context& ctx) {
    const AttemptInfo& attempt = ctx.attempt();
    const Eigen::Vector3d p = ctx.world().object_pose(cup_).translation();
    ctx.bus().set(goal_signal_, goal(p));  // the teacher and the carry go on seeing the cup
    const Eigen::Vector2d cup = p.head<2>();
    const Eigen::Vector2d palm = ctx.world().hand_pose().translation().head<2>();
    Following& f = following_;
    if (!f.started && (p.z() < table_.top_z || !table_.contains(cup)))
      return finish(ctx, p, false, "cup off the table before it was followed");
    if (attempt.time_s >= f.from_s - 1e-9) {
      if (!f.started) {
        f.started = true;
        f.cup0 = cup;
        f.palm0 = palm;
        const Eigen::Vector2d path = targets_.center(target_) - cup;
        if (path.norm() > 0) f.along = path.normalized();
      }
      f.gap = (palm - cup).norm() - radius_;
      const double along = (cup - f.cup0).dot(f.along);
      if (!f.cup_along.empty() && along > f.cup_along.back() + 1e-5) {  // moved this step
        f.carried_gap_sum += f.gap;
        f.carried_gap_max = std::max(f.carried_gap_max, f.gap);
        ++f.carried_steps;
        f.still_steps = 0;
      } else {
        ++f.still_steps;
      }
      f.cup_along.push_back(along);
      f.palm_along.push_back((palm - f.cup0).dot(f.along));
    }
    // Judged at the time limit, or once the robot stopped and the cup was put down (still
    // for rest_time_s after it was carried).
    const bool put_down = f.carried_steps > 0 && f.still_steps >= rest_time_s_ * ctx.rate_hz();
    if (out_of_time(attempt, time_limit_s_) || (put_down && robot_stopped(ctx.bus()))) {
      const double carried = f.carried_steps > 0 ? f.carried_gap_sum / f.carried_steps : INFINITY;
      const bool followed = carried <= follow_within_ && f.gap <= follow_within_;
      finish(ctx, p, followed,
             std::string(followed ? "followed the cup" : "did not follow") + ": palm " +
                 metres(carried) + " m from it while carried, " + metres(f.gap) + " m at the end");
    }
  }

  // The lag: how long after the cup the palm gets as far along its own way. At each tenth
  // p = 0.1 ... 0.9 of its travel along the path (from the start of the following to the
  // end), the time the palm first got that far minus the time the cup did; the median
  // (< 0: the palm ahead). Empty when either moved less than 1 mm.
  static std::string lag_s(const Following& f, double dt) {
    const std::vector<double>&c = f.cup_along, &h = f.palm_along;
    if (c.size() < 2 || std::abs(c.back() - c.front()) < 1e-3 ||
        std::abs(h.back() - h.front()) < 1e-3)
      return "";
    auto first_at = [](const std::vector<double>& x, double p) {
      size_t i = 0;
      while ((x[i] - x.front()) / (x.back() - x.front()) < p) ++i;  // ends at x.back(): p <= 1
      return static_cast<double>(i);
    };
    std::vector<double> lags;
    for (int k = 1; k <= 9; ++k)
      lags.push_back((first_at(h, k / 10.0) - first_at(c, k / 10.0)) * dt);
    std::nth_element(lags.begin(), lags.begin() + 4, lags.end());
    return std::to_string(lags[4]);
  }

  void annotate_following(Context& ctx) const {
    const Following& f = following_;
    if (!f.started) return;
    const Eigen::Vector2d palm = ctx.world().hand_pose().translation().head<2>();
    ctx.annotate("follow_gap_end_m", metres(f.gap));
    if (f.carried_steps > 0) {
      ctx.annotate("follow_gap_carried_m", metres(f.carried_gap_sum / f.carried_steps));
      ctx.annotate("follow_gap_carried_max_m", metres(f.carried_gap_max));
    }
    ctx.annotate("follow_lag_s", lag_s(f, 1.0 / ctx.rate_hz()));
    ctx.annotate("follow_cup_moved_m", metres(f.cup_along.back()));
    ctx.annotate("follow_palm_moved_m", metres((palm - f.palm0).dot(f.along)));
  }

  Eigen::Vector3d on_table(const Eigen::Vector2d& xy) const {
    return {xy.x(), xy.y(), table_.top_z + height_ / 2};
  }

  // The goal for the cup at `cup`: push it to this attempt's target, away from the other.
  std::vector<double> goal(const Eigen::Vector3d& cup) const {
    return targets_.push_goal(target_, cup_, cup, 2 * radius_, table_.top_z + height_ / 2,
                              table_.top_z);
  }

  void annotate_end(Context& ctx, const Eigen::Vector3d& p) const {
    ctx.annotate("end_x", metres(p.x()));
    ctx.annotate("end_y", metres(p.y()));
    ctx.annotate("target_error", metres((p.head<2>() - targets_.center(target_)).norm()));
  }

  Table table_;
  double radius_ = 0, height_ = 0, time_limit_s_ = 0;
  double follow_after_s_ = -1, follow_within_ = 0, rest_time_s_ = 0;
  bool follow_ = false;
  Following following_;
  std::vector<std::string> start_names_, tasks_;
  std::vector<StartSquare> starts_;
  TargetAreas targets_;
  VariantChooser chooser_;
  RestDetector rest_;
  Eigen::Isometry3d park_ = Eigen::Isometry3d::Identity();
  std::string goal_signal_, hypotheses_signal_;
  int cup_ = -1, task_ = 0, target_ = 0;
  std::vector<int> markers_;
  Eigen::Vector2d start_xy_ = Eigen::Vector2d::Zero();
  bool ended_ = false;
};

}  // namespace

HEBBSIM_PLUGIN(CupMoving, Task, "cup_moving",
               "move a red cup from one of two points on the table to one of two targets: four "
               "tasks, one hypothesis each");
