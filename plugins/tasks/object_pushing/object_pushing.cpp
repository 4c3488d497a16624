// Object pushing (paper §IV): a red cube starts at a random place in a d x d square and
// must be pushed to this attempt's target, one of (by default) two green markers on the
// far side of the table. Success: the cube's centre inside the target's area; the cube
// in another target's area, off the table, still outside when the robot stopped and the
// cube came to rest, or the time limit: failure.
#include "../common/task_common.hpp"

#include <hebbsim/plugin.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace hebbsim::tasks {

class ObjectPushing : public Plugin {
 public:
  static std::vector<ParamSpec> parameters() {
    std::vector<ParamSpec> specs = {
        {"d", ParamType::Double, "0.04",
         "side of the square the cube's centre starts in (m); the paper uses 0.04 and 0.02"},
        {"start_center", ParamType::Doubles, "[-0.33, -0.20]", "centre [x, y] of that square (m)"},
        {"cube_size", ParamType::Double, "0.04", "edge of the red cube (m)"},
        {"cube_mass", ParamType::Double, "0.1", "kg"},
        {"cube_friction", ParamType::Double, "0.5", "friction coefficient of the cube"},
        {"targets", ParamType::Any, "{left: [-0.38, -0.27], right: [-0.40, -0.195]}",
         "map name -> [x, y] centre of each target (m), in the order of the task.hypotheses "
         "channels"},
        {"target_size", ParamType::Doubles, "[0.07, 0.07]",
         "extent [along x, along y] of each target area (m): success when the cube's centre "
         "is inside it; the green marker shows exactly this area"},
        {"choice", ParamType::String, "balanced",
         "which target each attempt: balanced (each once per block, shuffled), random, cycle"},
        {"time_limit_s", ParamType::Double, "30",
         "fail after this long, unless the protocol gives the attempt its own limit"},
        {"rest_speed", ParamType::Double, "0.005",
         "after a stop, the cube is at rest below this speed (m/s) ..."},
        {"rest_time_s", ParamType::Double, "0.3", "... held this long (s)"},
        {"park_at", ParamType::Doubles, "[0.6, -0.3, -0.58]",
         "where the cube rests in phases that do not run this task: on the floor behind the "
         "robot, out of sight (m; z = the floor's height + half the cube)"},
    };
    for (ParamSpec& s : table_parameters()) specs.push_back(s);
    return specs;
  }

  void configure(const Params& params, Context& ctx) override {
    table_ = read_table(params);
    d_ = params.get_double("d");
    if (!(d_ > 0)) params.fail("d", "must be > 0 (the side of the start square, m)");
    cube_size_ = params.get_double("cube_size");
    if (!(cube_size_ > 0)) params.fail("cube_size", "must be > 0");
    start_center_ = read_xy(params.node("start_center"), "start_center");
    if (!table_.contains(start_center_, d_ / 2 + cube_size_ / 2))  // blame what was written
      params.fail(params.given("start_center") || !params.given("d") ? "start_center" : "d",
                  "the start square (d = " + metres(d_) + " m around " + metres(start_center_.x()) +
                      ", " + metres(start_center_.y()) + ") with the cube must lie on the table");
    target_half_ = read_xy(params.node("target_size"), "target_size") / 2;
    if (target_half_.minCoeff() <= 0) params.fail("target_size", "both extents must be > 0");
    time_limit_s_ = params.get_double("time_limit_s");
    if (!(time_limit_s_ > 0)) params.fail("time_limit_s", "must be > 0");
    rest_ = RestDetector(params.get_double("rest_speed"), params.get_double("rest_time_s"));
    std::vector<double> park = params.get_doubles("park_at");
    if (park.size() != 3) params.fail("park_at", "must be [x, y, z] (m)");
    park_ = translation({park[0], park[1], park[2]});

    const Node& targets = params.node("targets");
    if (!targets.is_map() || targets.entries().empty())
      throw ConfigError(targets.where(), "targets must be a map name -> [x, y] with at least one entry");
    for (const auto& [name, value] : targets.entries()) {
      Eigen::Vector2d t = read_xy(value, "target '" + name + "'");
      if (!table_.contains(t, 0) || !table_.contains(t + target_half_, 0) ||
          !table_.contains(t - target_half_, 0))
        throw ConfigError(value.where(), "target '" + name + "' area is not on the table");
      for (size_t i = 0; i < target_names_.size(); ++i)
        if (overlap(t, targets_[i]))
          throw ConfigError(value.where(), "target '" + name + "' overlaps target '" +
                                               target_names_[i] + "': they must be distinct");
      Eigen::Vector2d start_half = Eigen::Vector2d::Constant(d_ / 2);
      if (((t - start_center_).cwiseAbs() - target_half_ - start_half).maxCoeff() < 0)
        throw ConfigError(value.where(), "target '" + name + "' overlaps the start square");
      target_names_.push_back(name);
      targets_.push_back(t);
    }
    chooser_ = VariantChooser(VariantChooser::parse(params, "choice"), targets_.size());

    World& world = ctx.world();
    ObjectSpec cube;
    cube.name = ctx.instance() + ".cube";
    cube.shape = Shape::Box;
    cube.size = Eigen::Vector3d::Constant(cube_size_);
    cube.rgba = {1, 0, 0, 1};
    cube.mass = params.get_double("cube_mass");
    cube.friction = params.get_double("cube_friction");
    cube.pose = translation(on_table(start_center_));
    cube_ = world.add_object(cube);
    for (size_t i = 0; i < targets_.size(); ++i) {
      ObjectSpec marker;
      marker.name = ctx.instance() + ".target." + target_names_[i];
      marker.shape = Shape::Box;
      marker.size = {2 * target_half_.x(), 2 * target_half_.y(), kMarkerThickness};
      marker.rgba = {0, 0.8f, 0, 1};
      marker.fixed = true;
      marker.collides = false;
      marker.pose = marker_pose(i);
      markers_.push_back(world.add_object(marker));
    }
  }

  // Declared at start so that networks see the channels when they start. Tasks that run in
  // the same experiment should name the same number of targets (one layout for the network).
  void start(Context& ctx) override {
    ctx.bus().publish(signals::kHypotheses, make_hypotheses(target_names_));
    ctx.bus().publish(goal::kSignal, goal::make_signal());
  }

  void begin_attempt(Context& ctx) override {
    ended_ = false;
    if (!ctx.attempt().task_active(ctx.instance())) {  // another task's phase: out of sight
      ended_ = true;
      ctx.world().set_object_pose(cube_, park_);  // it has mass: it must rest on something
      for (int m : markers_) ctx.world().set_object_pose(m, parked(m));
      return;
    }
    target_ = chooser_.next(ctx.rng());
    start_ = start_center_ + Eigen::Vector2d(uniform(ctx.rng(), -d_ / 2, d_ / 2),
                                             uniform(ctx.rng(), -d_ / 2, d_ / 2));
    ctx.world().set_object_pose(cube_, translation(on_table(start_)));
    for (size_t i = 0; i < markers_.size(); ++i)
      ctx.world().set_object_pose(markers_[i], marker_pose(i));
    rest_.reset(on_table(start_));
    Signal hypotheses = make_hypotheses(target_names_);
    hypotheses.values = one_hot(target_, targets_.size());
    ctx.bus().publish(signals::kHypotheses, hypotheses);
    ctx.bus().publish(goal::kSignal, goal::make_signal());
    publish_goal(ctx, on_table(start_));
    ctx.annotate("task", "object_pushing");
    ctx.annotate("target", target_names_[target_]);
    ctx.annotate("d", metres(d_));
    ctx.annotate("start_x", metres(start_.x()));
    ctx.annotate("start_y", metres(start_.y()));
  }

  void step(Context& ctx) override {
    if (ended_) return;
    const Eigen::Vector3d p = ctx.world().object_pose(cube_).translation();
    publish_goal(ctx, p);
    const AttemptInfo& attempt = ctx.attempt();
    const bool at_rest = rest_.update(p, 1.0 / ctx.rate_hz());

    if (p.z() < table_.top_z || !table_.contains(p.head<2>()))
      return finish(ctx, p, false, "cube off the table");
    // Upright on the table (not lifted, not balanced on the hand) and centre in an area.
    if (std::abs(p.z() - on_table(p.head<2>()).z()) < cube_size_ / 2) {
      for (size_t i = 0; i < targets_.size(); ++i) {
        if (!inside(p.head<2>(), targets_[i])) continue;
        if (static_cast<int>(i) == target_)
          return finish(ctx, p, true, "cube in target " + target_names_[i]);
        return finish(ctx, p, false, "cube in wrong target " + target_names_[i]);
      }
    }
    if (attempt.stopped && at_rest)
      return finish(ctx, p, false, "robot stopped, cube at rest outside the target");
    const double limit = attempt.time_limit_s > 0 ? attempt.time_limit_s : time_limit_s_;
    if (attempt.time_s >= limit - 1e-9) return finish(ctx, p, false, "time limit");
  }

  void end_attempt(bool /*success*/, Context& ctx) override {
    // Ended by someone else (the protocol's time limit, a stopped robot): still record
    // where the cube was.
    if (!ended_) annotate_end(ctx, ctx.world().object_pose(cube_).translation());
  }

 private:
  static constexpr double kMarkerThickness = 0.002;

  // Just above the table top, so the renderer never fights over the same depth.
  Eigen::Isometry3d marker_pose(size_t i) const {
    return translation({targets_[i].x(), targets_[i].y(), table_.top_z + kMarkerThickness / 2 + 0.0005});
  }
  Eigen::Vector3d on_table(const Eigen::Vector2d& xy) const {
    return {xy.x(), xy.y(), table_.top_z + cube_size_ / 2};
  }
  bool inside(const Eigen::Vector2d& p, const Eigen::Vector2d& target) const {
    return ((p - target).cwiseAbs() - target_half_).maxCoeff() <= 0;
  }
  bool overlap(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    return ((a - b).cwiseAbs() - 2 * target_half_).maxCoeff() < 0;
  }

  void publish_goal(Context& ctx, const Eigen::Vector3d& cube) {
    std::vector<double> g(goal::kCount, std::nan(""));
    g[goal::kAction] = goal::kPush;
    g[goal::kObject] = cube_;
    g[goal::kObjectX] = cube.x();
    g[goal::kObjectY] = cube.y();
    g[goal::kObjectZ] = cube.z();
    g[goal::kObjectSize] = cube_size_;
    g[goal::kTargetX] = targets_[target_].x();
    g[goal::kTargetY] = targets_[target_].y();
    g[goal::kTargetZ] = table_.top_z + cube_size_ / 2;
    g[goal::kTargetHalfX] = target_half_.x();
    g[goal::kTargetHalfY] = target_half_.y();
    // The nearest other target: where the cube must not go.
    double nearest = INFINITY;
    for (size_t i = 0; i < targets_.size(); ++i) {
      const double distance = (targets_[i] - targets_[target_]).norm();
      if (static_cast<int>(i) == target_ || distance >= nearest) continue;
      nearest = distance;
      g[goal::kAvoidX] = targets_[i].x();
      g[goal::kAvoidY] = targets_[i].y();
      g[goal::kAvoidZ] = table_.top_z;
    }
    ctx.bus().set(goal::kSignal, g);
  }

  void annotate_end(Context& ctx, const Eigen::Vector3d& p) {
    ctx.annotate("end_x", metres(p.x()));
    ctx.annotate("end_y", metres(p.y()));
    ctx.annotate("target_error", metres((p.head<2>() - targets_[target_]).norm()));
  }

  void finish(Context& ctx, const Eigen::Vector3d& p, bool success, const std::string& reason) {
    annotate_end(ctx, p);
    ended_ = true;
    ctx.end_attempt(success, reason);
  }

  Table table_;
  double d_ = 0, cube_size_ = 0, time_limit_s_ = 0;
  Eigen::Vector2d start_center_, target_half_, start_;
  Eigen::Isometry3d park_ = Eigen::Isometry3d::Identity();
  std::vector<std::string> target_names_;
  std::vector<Eigen::Vector2d> targets_;
  VariantChooser chooser_{VariantChooser::Mode::Balanced, 1};
  RestDetector rest_;
  int cube_ = -1;
  std::vector<int> markers_;
  int target_ = 0;
  bool ended_ = false;
};

}  // namespace hebbsim::tasks

HEBBSIM_PLUGIN(hebbsim::tasks::ObjectPushing, Task, "object_pushing",
               "push a red cube from a random start in a d x d square to one of the green targets")
