#include <cmath>
#include <hebbsim/goal.hpp>
#include <hebbsim/pushing_task.hpp>
#include <hebbsim/signals.hpp>

namespace hebbsim::tasks {

struct PushingTask::State {
  Table table;
  StartSquare start_square;
  TargetAreas targets;
  double cube_size = 0, time_limit_s = 0;
  Eigen::Isometry3d park = Eigen::Isometry3d::Identity();
  VariantChooser chooser;
  RestDetector rest;
  std::string goal_signal, hypotheses_signal;
  int cube = -1;
  std::vector<int> markers;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  int target = 0;
  bool ended = false;
  double demo_depth = 0;
  std::string entered;  // a demonstration going on after first entry: the verdict

  Eigen::Vector3d on_table(const Eigen::Vector2d& xy) const {
    return {xy.x(), xy.y(), table.top_z + cube_size / 2};
  }
};

PushingTask::PushingTask() : s_(std::make_unique<State>()) {}
PushingTask::~PushingTask() = default;

const TargetAreas& PushingTask::targets() const { return s_->targets; }
int PushingTask::target() const { return s_->target; }

std::vector<ParamSpec> PushingTask::parameters() {
  std::vector<ParamSpec> specs = {
      ParamSpec{"d", ParamType::Double, "0.04",
                "side of the square the cube's centre starts in (m); the paper uses 0.04 and 0.02"}
          .above(0),
      {"start_center", ParamType::Doubles, "[-0.33, -0.20]", "centre [x, y] of that square (m)"},
      ParamSpec{"cube_size", ParamType::Double, "0.04", "edge of the red cube (m)"}.above(0),
      ParamSpec{"cube_mass", ParamType::Double, "0.1", "kg"}.above(0),
      ParamSpec{"cube_friction", ParamType::Double, "0.5", "friction coefficient of the cube"}
          .at_least(0),
      {"targets", ParamType::Any, "{left: [-0.38, -0.28], right: [-0.40, -0.195]}",
       "map name -> [x, y] centre of each target (m), in the order of the hypotheses channels"},
      ParamSpec{"target_size", ParamType::Doubles, "[0.07, 0.07]",
                "extent [along x, along y] of each target area (m): success when the cube's centre "
                "is inside it; the green marker shows exactly this area"}
          .above(0),
      {"choice", ParamType::String, "balanced",
       "which target each attempt: balanced (each once per block, shuffled), random, cycle"},
      ParamSpec{"time_limit_s", ParamType::Double, "30",
                "fail after this long, unless the protocol gives the attempt its own limit"}
          .above(0),
      ParamSpec{"rest_speed", ParamType::Double, "0.005",
                "after a stop, the cube is at rest below this speed (m/s) ..."}
          .at_least(0),
      ParamSpec{"rest_time_s", ParamType::Double, "0.3", "... held this long (s)"}.at_least(0),
      ParamSpec{"demo_depth", ParamType::Double, "0",
                "0: every attempt ends when the cube first enters a target. Above 0, an attempt "
                "the teacher acts throughout (a demonstration) goes on after the cube entered "
                "its target until the cube's centre is within this fraction of the area's half "
                "size (the scripted teacher stops at 0.6); success is still judged at first "
                "entry"}
          .in(0, 1),
      {"park_at", ParamType::Doubles, "[0.6, -0.3, -0.58]",
       "where the cube rests in phases that do not run this task: on the floor behind the "
       "robot, out of sight (m; z = the floor's height + half the cube)"},
  };
  for (ParamSpec& s : Table::parameters()) specs.push_back(s);
  return specs;
}

void PushingTask::configure(const Params& params, Context& ctx) {
  State& s = *s_;
  s.table = Table::read(params);
  const double d = params.get_double("d");
  s.cube_size = params.get_double("cube_size");
  s.start_square = {read_xy(params.node("start_center"), "start_center"), d};
  const Eigen::Vector2d& c = s.start_square.center;
  if (!s.table.contains(c, d / 2 + s.cube_size / 2))  // blame what was written
    params.fail(params.given("start_center") || !params.given("d") ? "start_center" : "d",
                "the start square (d = " + metres(d) + " m around " + metres(c.x()) + ", " +
                    metres(c.y()) + ") with the cube must lie on the table");
  const Eigen::Vector2d half = read_xy(params.node("target_size"), "target_size") / 2;
  s.time_limit_s = params.get_double("time_limit_s");
  s.rest = RestDetector(params.get_double("rest_speed"), params.get_double("rest_time_s"));
  s.demo_depth = params.get_double("demo_depth");
  const std::vector<double> park = params.get_doubles("park_at");
  if (park.size() != 3) params.fail("park_at", "must be [x, y, z] (m)");
  s.park = translation({park[0], park[1], park[2]});

  const Node& targets = params.node("targets");
  s.targets = TargetAreas(targets, half, s.table);
  for (int i = 0; i < s.targets.size(); ++i)
    if (s.start_square.overlaps(s.targets.center(i), half))
      throw ConfigError(targets.entries()[i].second.where(),
                        "target '" + s.targets.name(i) + "' overlaps the start square");
  s.chooser = VariantChooser(VariantChooser::parse(params, "choice"), s.targets.size());
  ctx.offers_variants(s.targets.names());

  s.goal_signal = ctx.instance() + ".goal";
  s.hypotheses_signal = ctx.instance() + ".hypotheses";
  ctx.publishes(s.goal_signal, {}, Goal::signal().channels);
  ctx.publishes(s.hypotheses_signal, params.where("targets"),
                hypotheses(s.targets.names()).channels);
  ctx.shares(s.goal_signal, signals::kGoal);
  ctx.shares(s.hypotheses_signal, signals::kHypotheses);
  ctx.reads(signals::kStopped, {}, Need::Optional);

  World& world = ctx.edit_world();
  ObjectSpec cube;
  cube.name = ctx.instance() + ".cube";
  cube.shape = Shape::Box;
  cube.size = Eigen::Vector3d::Constant(s.cube_size);
  cube.rgba = {1, 0, 0, 1};
  cube.mass = params.get_double("cube_mass");
  cube.friction = params.get_double("cube_friction");
  cube.pose = translation(s.on_table(c));
  s.cube = world.add_object(cube);
  s.markers = s.targets.add_markers(world, ctx.instance() + ".target.", s.table);
}

void PushingTask::start(Context& ctx) {
  ctx.bus().publish(s_->hypotheses_signal, hypotheses(s_->targets.names()));
  ctx.bus().publish(s_->goal_signal, Goal::signal());
}

namespace {

// The goal for the cube at `cube` and target `target`.
std::vector<double> goal_values(const TargetAreas& targets, int target, int cube_id,
                                const Eigen::Vector3d& cube, double cube_size, double top_z) {
  return targets.push_goal(target, cube_id, cube, cube_size, top_z + cube_size / 2, top_z);
}

void annotate_end(Context& ctx, const Eigen::Vector3d& p, const Eigen::Vector2d& target) {
  ctx.annotate("end_x", metres(p.x()));
  ctx.annotate("end_y", metres(p.y()));
  ctx.annotate("target_error", metres((p.head<2>() - target).norm()));
}

}  // namespace

void PushingTask::begin_attempt(Context& ctx) {
  State& s = *s_;
  s.ended = false;
  s.entered.clear();
  World& world = ctx.edit_world();
  if (!ctx.attempt().task_active(ctx.instance())) {  // another task's phase: out of sight
    s.ended = true;
    world.set_object_pose(s.cube, s.park);  // it has mass: it must rest on something
    park(world, s.markers);
    return;
  }
  s.target = s.chooser.next(ctx.rng(), allowed_variants(ctx, s.targets.names()));
  s.start = s.start_square.sample(ctx.rng());
  world.set_object_pose(s.cube, translation(s.on_table(s.start)));
  for (size_t i = 0; i < s.markers.size(); ++i)
    world.set_object_pose(s.markers[i], s.targets.marker_pose(static_cast<int>(i), s.table));
  s.rest.reset(s.on_table(s.start));
  ctx.bus().publish(s.hypotheses_signal, hypotheses(s.targets.names(), s.target));
  ctx.bus().publish(s.goal_signal, Goal::signal());
  ctx.bus().set(s.goal_signal, goal_values(s.targets, s.target, s.cube, s.on_table(s.start),
                                           s.cube_size, s.table.top_z));
  ctx.annotate("task", "object_pushing");
  ctx.annotate("target", s.targets.name(s.target));
  ctx.annotate("d", metres(s.start_square.side));
  ctx.annotate("start_x", metres(s.start.x()));
  ctx.annotate("start_y", metres(s.start.y()));
}

std::optional<PushingTask::Verdict> PushingTask::judge(const Eigen::Vector3d& /*cube*/,
                                                       int area) const {
  if (area < 0) return std::nullopt;
  if (area == s_->target) return Verdict{true, "cube in target " + s_->targets.name(area)};
  return Verdict{false, "cube in wrong target " + s_->targets.name(area)};
}

void PushingTask::step(Context& ctx) {
  State& s = *s_;
  if (s.ended) return;
  const Eigen::Vector3d p = ctx.world().object_pose(s.cube).translation();
  ctx.bus().set(s.goal_signal,
                goal_values(s.targets, s.target, s.cube, p, s.cube_size, s.table.top_z));
  const AttemptInfo& attempt = ctx.attempt();
  const bool at_rest = s.rest.update(p, 1.0 / ctx.rate_hz());
  auto finish = [&](bool success, const std::string& reason) {
    annotate_end(ctx, p, s.targets.center(s.target));
    s.ended = true;
    ctx.end_attempt(success, reason);
  };

  if (p.z() < s.table.top_z || !s.table.contains(p.head<2>()))
    return finish(false, "cube off the table");
  // Upright on the table (not lifted, not balanced on the hand): judged where it is.
  if (std::abs(p.z() - s.on_table(p.head<2>()).z()) < s.cube_size / 2) {
    if (const std::optional<Verdict> v = judge(p, s.targets.area_of(p.head<2>()))) {
      const bool demonstration = s.demo_depth > 0 && attempt.takeover_s < 0;
      if (!(demonstration && v->success)) return finish(v->success, v->reason);
      s.entered = v->reason;
      const Eigen::Vector2d off = p.head<2>() - s.targets.center(s.target);
      if ((off.cwiseAbs() - s.demo_depth * s.targets.half()).maxCoeff() <= 0)
        return finish(true, v->reason);
    }
  }
  if (!s.entered.empty() && out_of_time(attempt, s.time_limit_s))
    return finish(true, s.entered + ", not yet as deep as demo_depth");
  if (robot_stopped(ctx.bus()) && at_rest)
    return finish(false, "robot stopped, cube at rest outside the target");
  if (out_of_time(attempt, s.time_limit_s)) return finish(false, "time limit");
}

void PushingTask::end_attempt(bool /*success*/, Context& ctx) {
  // Ended by someone else (the protocol's time limit, a stopped robot): still record
  // where the cube was.
  if (!s_->ended)
    annotate_end(ctx, ctx.world().object_pose(s_->cube).translation(),
                 s_->targets.center(s_->target));
}

}  // namespace hebbsim::tasks
