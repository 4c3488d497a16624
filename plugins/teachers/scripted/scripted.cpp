// A scripted demonstrator standing in for the paper's human with a 6-DOF SpaceNavigator:
// it watches the scene (task.goal and the world's object poses), decides a Cartesian hand
// velocity like a person would (approach behind the cube on the line to the target, push,
// stop at the target; or come down on the green sphere), and turns it into the 6 commanded
// joint velocities through the hand Jacobian (damped least squares, Table II limits).
// Every attempt it varies speed, path, timing and adds smooth noise, all from its seed. It
// never knows when the robot will take over and keeps publishing its best guess throughout.
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <hebbsim/arm_teacher.hpp>
#include <hebbsim/goal.hpp>
#include <hebbsim/plugin.hpp>
#include <hebbsim/random.hpp>
#include <hebbsim/signals.hpp>
#include <optional>
#include <string>
#include <vector>

namespace hebbsim::teachers {

class Scripted : public Plugin {
 public:
  // Long: a flat list of the teacher's parameters, one declaration each.
  static std::vector<ParamSpec> parameters() {
    return ArmTeacherSignals::parameters({
        ParamSpec{"speed", ParamType::Double, "0.04", "typical hand speed when moving freely (m/s)"}
            .above(0),
        ParamSpec{"push_speed", ParamType::Double, "0.015",
                  "typical hand speed while pushing (m/s)"}
            .above(0),
        ParamSpec{"press_speed", ParamType::Double, "0.02",
                  "typical speed coming down on a sphere (m/s)"}
            .above(0),
        ParamSpec{"variation", ParamType::Double, "0.2",
                  "per-attempt spread of those speeds: a factor drawn from [1 - v, 1 + v]"}
            .at_least(0)
            .below(1),
        ParamSpec{"reaction_s", ParamType::Doubles, "[0.2, 0.6]",
                  "[min, max] delay before the first movement (s)"}
            .at_least(0),
        ParamSpec{"pause_s", ParamType::Doubles, "[0.0, 0.4]",
                  "[min, max] pause behind the cube before pushing (s)"}
            .at_least(0),
        ParamSpec{"noise", ParamType::Double, "0.004",
                  "standard deviation of the smooth (Ornstein-Uhlenbeck) velocity noise (m/s)"}
            .at_least(0),
        ParamSpec{"noise_tau_s", ParamType::Double, "0.5", "correlation time of that noise (s)"}
            .above(0),
        ParamSpec{"path_spread", ParamType::Double, "0.01",
                  "per-attempt random sideways offset of the approach path (m)"}
            .at_least(0),
        {"push_point", ParamType::Doubles, "[0.07, 0, 0.010]",
         "the point of the hand (palm frame, m) steered while pushing: the fingertips"},
        {"push_point_spread", ParamType::Doubles, "[0, 0, 0]",
         "per attempt, the point pushed with moves by up to this much from push_point (palm "
         "frame, m, each axis): a person meets the cube with whatever part of the hand comes"},
        {"contact", ParamType::String, "point",
         "what pushes: point = push_point, the hand held as it starts; back = the back of "
         "the hand (the palm frame's z = 0 face), turned about the vertical to face the push "
         "(at most max_turn), at a part along it drawn per attempt (back_along); either = "
         "the back where the push is within max_turn of where it faces at the start, else "
         "push_point: a person uses any part of the hand, fingers or wrist"},
        {"back_along", ParamType::Doubles, "[0.03, 0.07]",
         "with contact: back, [min, max] of the part of the back that pushes (palm frame x, "
         "m: 0.07 the fingertips, 0 the palm's centre), drawn per attempt"},
        {"route", ParamType::String, "side",
         "where the cube is pushed: side = the nearest point well inside the target area on "
         "the side away from the other target; around = the nearest point well inside it, by "
         "way of the other target's corner when the straight push would cross it"},
        ParamSpec{"turn_with_push", ParamType::Double, "0",
                  "once behind the cube, the palm's orientation held turns about the vertical "
                  "by this fraction of the push's angle from straight ahead (away from the "
                  "body): a person turns the hand towards where it pushes"}
            .in(0, 1),
        ParamSpec{"max_turn", ParamType::Double, "60",
                  "with contact: back, the most the hand turns about the vertical (deg)"}
            .in(0, 180),
        {"press_point", ParamType::Doubles, "[-0.021, 0.028, 0.014]",
         "the point of the hand (palm frame, m) brought onto a sphere: the palm's lower edge"},
        {"push_height", ParamType::Double, "0.015",
         "height of the push point above the cube's centre while pushing (m)"},
        ParamSpec{"clearance", ParamType::Double, "0.01",
                  "gap kept behind the cube before the push begins (m)"}
            .at_least(0),
        ParamSpec{"contact_offset", ParamType::Double, "0.012",
                  "distance from the push point to the hand's surface that meets the cube (m)"}
            .at_least(0),
        ParamSpec{"lift", ParamType::Double, "0.06",
                  "height above the object at which the hand travels over it (m)"}
            .at_least(0),
        ParamSpec{"press_depth", ParamType::Double, "0.015",
                  "how far below the sphere's top the palm aims when pressing (m)"}
            .at_least(0),
        ParamSpec{"smoothing_s", ParamType::Double, "0.3",
                  "time constant of the hand's velocity response, a person's smoothness (s)"}
            .at_least(0),
        ParamSpec{"position_gain", ParamType::Double, "2.0", "1/s, towards a point"}.above(0),
        {"approach", ParamType::String, "corner",
         "how the hand gets behind the cube: corner = across at its height, then down, then a "
         "pause (pause_s) lining up; direct = one descending path to the push start, no "
         "pause; neutral = as corner, but the first time to the point behind the cube on the "
         "bisector of the pushes to both targets, lining up for its own target only there"},
    });
  }

  void configure(const Params& params, Context& ctx) override {
    io_.configure(params, ctx);
    speed_ = params.get_double("speed");
    push_speed_ = params.get_double("push_speed");
    press_speed_ = params.get_double("press_speed");
    variation_ = params.get_double("variation");
    reaction_ = read_range(params, "reaction_s");
    pause_ = read_range(params, "pause_s");
    noise_ = params.get_double("noise");
    noise_tau_ = params.get_double("noise_tau_s");
    path_spread_ = params.get_double("path_spread");
    push_height_ = params.get_double("push_height");
    clearance_ = params.get_double("clearance");
    contact_offset_ = params.get_double("contact_offset");
    lift_ = params.get_double("lift");
    press_depth_ = params.get_double("press_depth");
    smoothing_ = params.get_double("smoothing_s");
    position_gain_ = params.get_double("position_gain");
    const std::string approach = params.get_string("approach");
    if (approach != "corner" && approach != "direct" && approach != "neutral")
      params.fail("approach", "must be corner, direct or neutral, not '" + approach + "'");
    direct_ = approach == "direct";
    neutral_ = approach == "neutral";
    const std::string contact = params.get_string("contact");
    if (contact != "point" && contact != "back" && contact != "either")
      params.fail("contact", "must be point, back or either, not '" + contact + "'");
    back_ = contact == "back";
    either_ = contact == "either";
    back_along_ = read_range(params, "back_along");
    turn_with_push_ = params.get_double("turn_with_push");
    const std::string route = params.get_string("route");
    if (route != "side" && route != "around")
      params.fail("route", "must be side or around, not '" + route + "'");
    around_ = route == "around";
    max_turn_ = params.get_double("max_turn") * M_PI / 180;
    auto point = [&](const char* name) {
      std::vector<double> v = params.get_doubles(name);
      if (v.size() != 3) params.fail(name, "must be [x, y, z] in the palm frame (m)");
      return Eigen::Vector3d(v[0], v[1], v[2]);
    };
    push_point_ = point("push_point");
    push_spread_ = point("push_point_spread");
    if (push_spread_.minCoeff() < 0) params.fail("push_point_spread", "must not be negative");
    press_point_ = point("press_point");
  }

  void start(Context& ctx) override { io_.start(ctx); }

  void begin_attempt(Context& ctx) override {
    std::mt19937_64& rng = ctx.rng();
    auto factor = [&] { return uniform(rng, 1 - variation_, 1 + variation_); };
    speed_now_ = speed_ * factor();
    push_speed_now_ = push_speed_ * factor();
    press_speed_now_ = press_speed_ * factor();
    reaction_now_ = uniform(rng, reaction_[0], reaction_[1]);
    pause_now_ = uniform(rng, pause_[0], pause_[1]);
    if (direct_) pause_now_ = 0;  // drawn all the same: the other draws stay as they were
    side_offset_ = uniform(rng, -path_spread_, path_spread_);
    height_offset_ = uniform(rng, -0.3, 0.3) * path_spread_;
    // Drawn only where used, so that contact: point keeps every other draw as it was.
    along_now_ = back_ || either_ ? uniform(rng, back_along_[0], back_along_[1]) : 0.0;
    push_now_ = push_point_;
    if (!push_spread_.isZero())  // drawn only when spread, so that other draws stay as they were
      for (int k = 0; k < 3; ++k) push_now_[k] += uniform(rng, -push_spread_[k], push_spread_[k]);
    use_back_ = back_;
    phase_ = Phase::Wait;
    phase_since_ = 0;
    pushed_ = false;
    velocity_.setZero();
    noise_state_.setZero();
    orientation_ = rest_orientation_ = ctx.world().hand_pose().linear();
    heading_ = rest_heading();
  }

  void step(Context& ctx) override {
    const double dt = 1.0 / ctx.rate_hz();
    const double t = ctx.attempt().time_s;
    const Signal* g = io_.goal(ctx);
    Eigen::Vector3d wanted = Eigen::Vector3d::Zero();
    const bool pushing = g && g->values[Goal::kAction] == Goal::kPush;
    tool_ = pushing ? push_now_ : press_point_;
    if (g && std::isfinite(g->values[Goal::kAction]) && t >= reaction_now_)
      wanted = pushing ? push(ctx, g->values, t) : press(ctx, g->values, t);
    if (phase_ == Phase::Wait && t >= reaction_now_) enter(Phase::Approach, t);
    // A person's hand does not jump: first-order response, plus smooth tremor/drift.
    const double a = smoothing_ > 0 ? 1 - std::exp(-dt / smoothing_) : 1.0;
    velocity_ += a * (wanted - velocity_);
    const double decay = std::exp(-dt / noise_tau_);
    for (int k = 0; k < 3; ++k)
      noise_state_[k] =
          decay * noise_state_[k] + noise_ * std::sqrt(1 - decay * decay) * gaussian(ctx.rng());
    Eigen::Vector3d v = velocity_;
    if (wanted.norm() > 1e-6) v += noise_state_;  // no tremor while deliberately still

    // Holding still is exactly still (no orientation hold creeping into the command).
    const bool still = wanted.isZero() && v.norm() < 1e-4;
    const ArmSolver& solver = io_.solver();
    std::vector<double> command(solver.joints(), 0.0);
    if (!still)
      command = use_back_ && pushing ? solver.solve_heading(ctx.world(), v, tool_, kBack, heading_)
                                     : solver.solve(ctx.world(), v, tool_, orientation_);
    io_.set(ctx, command, static_cast<int>(phase_));
  }

 private:
  enum class Phase { Wait = 0, Approach = 1, Align = 2, Push = 3, Done = 4 };
  inline static const Eigen::Vector3d kBack{0, 0, -1};  // palm frame: the back's normal
  static constexpr double kTurned = 5 * M_PI / 180;     // facing the push, near enough

  void enter(Phase p, double t) {
    phase_ = p;
    phase_since_ = t;
  }

  // Velocity towards a point: full speed far away, slowing in the last centimetres.
  Eigen::Vector3d towards(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                          double speed) const {
    Eigen::Vector3d d = to - from;
    double n = d.norm();
    if (n < 1e-9) return Eigen::Vector3d::Zero();
    return d / n * std::min(speed, position_gain_ * n);
  }

  Eigen::Vector3d tool_position(const World& world) const { return world.hand_pose() * tool_; }

  // The direction of a push by `d` (away from the robot if there is no way left).
  static Eigen::Vector2d unit(const Eigen::Vector2d& d) {
    const double n = d.norm();
    return n > 1e-6 ? Eigen::Vector2d(d / n) : Eigen::Vector2d(-1, 0);
  }

  // Where to push the cube to reach `target`: the nearest point well inside its area, as a
  // person would (the shortest push), on the side away from `avoid` (NaN: no other target).
  static Eigen::Vector2d aim_point(const Eigen::Vector2d& cube, const Eigen::Vector2d& target,
                                   const Eigen::Vector2d& avoid, const Eigen::Vector2d& area) {
    Eigen::Vector2d aim = cube.cwiseMax(target - 0.5 * area).cwiseMin(target + 0.5 * area);
    if (avoid.allFinite()) {
      const Eigen::Vector2d away = (target - avoid).cwiseQuotient(area);
      const int axis = std::abs(away.x()) > std::abs(away.y()) ? 0 : 1;
      aim[axis] = target[axis] + (away[axis] > 0 ? 0.4 : -0.4) * area[axis];
    }
    return aim;
  }

  // route: around. The nearest point well inside the target's area; when the straight push
  // there would take the cube over the other target's area (with a margin for the cube),
  // first the corner of that area on the shorter way round.
  static Eigen::Vector2d route_point(const Eigen::Vector2d& cube, const Eigen::Vector2d& target,
                                     const Eigen::Vector2d& avoid, const Eigen::Vector2d& half,
                                     double margin) {
    const Eigen::Vector2d aim = cube.cwiseMax(target - 0.6 * half).cwiseMin(target + 0.6 * half);
    if (!avoid.allFinite()) return aim;
    const Eigen::Vector2d box = half + Eigen::Vector2d::Constant(margin);
    auto crosses = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      // Does the segment a-b meet the box around `avoid` (slab test)?
      double lo = 0, hi = 1;
      for (int k = 0; k < 2; ++k) {
        const double d = b[k] - a[k], o0 = avoid[k] - box[k] - a[k], o1 = avoid[k] + box[k] - a[k];
        if (std::abs(d) < 1e-12) {
          if (o0 > 0 || o1 < 0) return false;
          continue;
        }
        const double t0 = std::min(o0 / d, o1 / d), t1 = std::max(o0 / d, o1 / d);
        lo = std::max(lo, t0), hi = std::min(hi, t1);
      }
      return lo < hi;
    };
    if (!crosses(cube, aim)) return aim;
    Eigen::Vector2d best = aim;
    double shortest = 1e9;
    for (const double sx : {-1.0, 1.0})
      for (const double sy : {-1.0, 1.0}) {
        const Eigen::Vector2d corner = avoid + (box * 1.02).cwiseProduct(Eigen::Vector2d(sx, sy));
        const double length = (corner - cube).norm() + (aim - corner).norm();
        if (length < shortest && !crosses(cube, corner)) best = corner, shortest = length;
      }
    // At the corner (or blocked all round): on to the target.
    return (best - cube).norm() > 0.01 ? best : aim;
  }

  // The back's heading at the start of the attempt, and how far the back is now from the
  // heading wanted (rad).
  Eigen::Vector2d rest_heading() const {
    const Eigen::Vector3d back = rest_orientation_ * kBack;
    return Eigen::Vector2d(back.x(), back.y()).normalized();
  }
  double heading_error(const World& world) const {
    const Eigen::Vector3d now = world.hand_pose().linear() * kBack;
    return std::abs(signed_turn(now.head<2>(), heading_));
  }
  // The turn about the vertical from heading `from` to heading `to` (rad, in -pi..pi).
  static double signed_turn(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
    return std::atan2(from.x() * to.y() - from.y() * to.x(), from.dot(to));
  }

  double turn_error(const World& world) const {
    return Eigen::AngleAxisd(orientation_ * world.hand_pose().linear().transpose()).angle();
  }

  // With contact: back, the heading the back of the hand turns to: the push's, as far as
  // max_turn from the back's heading at the start allows.
  Eigen::Vector2d facing(const Eigen::Vector2d& u) const {
    return Eigen::Rotation2Dd(std::clamp(turn_to(u), -max_turn_, max_turn_)) * rest_heading();
  }
  // The turn about the vertical from the back's heading at the start to `u` (rad).
  double turn_to(const Eigen::Vector2d& u) const { return signed_turn(rest_heading(), u); }

  // Where the hand is against the cube, this tick of a push.
  struct Contact {
    Eigen::Vector3d cube, hand;
    Eigen::Vector2d u, u_in, side, rel, pre;  // u_in: the approach's push direction
    double half = 0, contact = 0, z_push = 0;
    bool neutral = false;
  };

  // Where to push the cube for `target`, by the route chosen.
  Eigen::Vector2d aim(const Eigen::Vector2d& cube, const Eigen::Vector2d& target,
                      const Eigen::Vector2d& avoid, const Eigen::Vector2d& area,
                      double half) const {
    return around_ ? route_point(cube, target, avoid, area, half + 0.005)
                   : aim_point(cube, target, avoid, area);
  }

  // Neutral, until the first push: the approach lines up behind the cube on the bisector of
  // the pushes to either target (the same whichever it is), so that nothing in the arm's
  // motion tells the target until the line-up (but with contact: either the part of the hand
  // it steers does; with route: around the bisector is of the straight pushes, not the routes).
  static Eigen::Vector2d neutral_direction(const Eigen::Vector2d& cube, const Eigen::Vector2d& u,
                                           const Eigen::Vector2d& target,
                                           const Eigen::Vector2d& avoid,
                                           const Eigen::Vector2d& area) {
    const Eigen::Vector2d to_other = aim_point(cube, avoid, target, area) - cube;
    const Eigen::Vector2d bisector = u + unit(to_other);  // the same sum either way
    return bisector.norm() > 1e-6 ? unit(bisector) : u;
  }

  // The part of the hand that pushes and how it is held, for a push along `u`.
  void hold_hand(const Eigen::Vector2d& u, bool lined_up) {
    if (either_ && !lined_up) use_back_ = std::abs(turn_to(u)) <= max_turn_;
    if (use_back_) {
      // The hand turns to face the push once behind the cube, not on the way (where a
      // turning hand would sweep the cube).
      tool_ = {along_now_, 0, 0};
      heading_ = facing(lined_up ? u : rest_heading());
    }
    if (turn_with_push_ > 0) {
      const double away = std::atan2(u.y(), -u.x());  // from straight ahead, to the right
      orientation_ = lined_up ? Eigen::Matrix3d(Eigen::AngleAxisd(-turn_with_push_ * away,
                                                                  Eigen::Vector3d::UnitZ()) *
                                                rest_orientation_)
                              : rest_orientation_;
    }
  }

  Eigen::Vector3d push(Context& ctx, const std::vector<double>& g, double t) {
    const World& world = ctx.world();
    Contact c;
    c.cube = world.object_pose(static_cast<int>(g[Goal::kObject])).translation();
    const Eigen::Vector2d cube = c.cube.head<2>();
    const Eigen::Vector2d target(g[Goal::kTargetX], g[Goal::kTargetY]);
    c.half = g[Goal::kObjectSize] / 2;
    const Eigen::Vector2d area(g[Goal::kTargetHalfX], g[Goal::kTargetHalfY]);
    const Eigen::Vector2d avoid(g[Goal::kAvoidX], g[Goal::kAvoidY]);
    const Eigen::Vector2d to_target = aim(cube, target, avoid, area, c.half) - cube;
    c.u = unit(to_target);
    c.neutral = neutral_ && !pushed_ && avoid.allFinite();
    c.u_in = c.neutral ? neutral_direction(cube, c.u, target, avoid, area) : c.u;
    hold_hand(c.u, phase_ == Phase::Align || phase_ == Phase::Push);
    c.hand = tool_position(world);
    // In the target area with some margin: done, hold still (the task judges).
    if (((cube - target).cwiseAbs() - 0.6 * area).maxCoeff() <= 0) {
      enter(Phase::Done, t);
      return Eigen::Vector3d::Zero();
    }
    // The reaction tick still runs in Wait and falls through to the push below: corner and
    // direct keep that one tick's nudge along the push (every reported result has it); the
    // neutral approach must not show the target with it.
    if (neutral_ && phase_ == Phase::Wait) enter(Phase::Approach, t);
    if (phase_ == Phase::Done) enter(Phase::Approach, t);  // it slid out again
    c.side = {-c.u.y(), c.u.x()};
    c.z_push = c.cube.z() + push_height_ + height_offset_;
    c.contact = c.half + contact_offset_;  // push point to cube centre, touching
    c.rel = c.hand.head<2>() - cube;
    const double along = c.rel.dot(c.u), across = c.rel.dot(c.side);
    // Lost the cube (it slipped sideways or the hand got past it): start over.
    if (phase_ == Phase::Push && (std::abs(across) > c.half + 0.005 || along > -0.5 * c.half))
      enter(Phase::Approach, t);
    c.pre = cube - c.u * (c.contact + clearance_) + c.side * side_offset_;
    if (phase_ == Phase::Approach)
      if (const std::optional<Eigen::Vector3d> v = approach_cube(c, t)) return *v;
    if (phase_ == Phase::Align)
      if (const std::optional<Eigen::Vector3d> v = line_up(c, world, t)) return *v;
    // Push: along the line to the target, steering the hand back onto the line through the
    // cube's centre, slowing as the cube nears the target.
    const double speed = push_speed_now_ * std::clamp(to_target.norm() / 0.05, 0.5, 1.0);
    const Eigen::Vector2d v = c.u * speed - c.side * (position_gain_ * across);
    return {v.x(), v.y(), position_gain_ * (c.z_push - c.hand.z())};
  }

  // Behind the cube, over it first if need be; then on to the line-up (no velocity).
  std::optional<Eigen::Vector3d> approach_cube(const Contact& c, double t) {
    const Eigen::Vector2d side_in(-c.u_in.y(), c.u_in.x());
    const Eigen::Vector2d pre_in =
        c.cube.head<2>() - c.u_in * (c.contact + clearance_) + side_in * side_offset_;
    const double along_in = c.rel.dot(c.u_in), across_in = c.rel.dot(side_in);
    const bool behind = along_in < -(c.contact - 0.003) && std::abs(across_in) < c.half + 0.02;
    const double over = c.cube.z() + c.half + lift_;
    const Eigen::Vector3d& hand = c.hand;
    if ((hand.head<2>() - pre_in).norm() > 0.012) {
      // Not behind the cube and low: up first, so as not to knock it on the way.
      if (!behind && hand.z() < over - 0.4 * lift_)
        return towards(hand, {hand.x(), hand.y(), over}, speed_now_);
      // Direct: once on the pushing side of the cube, descend while travelling.
      if (direct_ && along_in < -(c.contact - 0.003))
        return towards(hand, {pre_in.x(), pre_in.y(), c.z_push}, speed_now_);
      return towards(hand, {pre_in.x(), pre_in.y(), std::max(c.z_push, hand.z())}, speed_now_);
    }
    const Eigen::Vector3d down(pre_in.x(), pre_in.y(), c.z_push);
    // The neutral point is only a waypoint, at times at the edge of the arm's reach:
    // near it is enough.
    if ((hand - down).norm() > (c.neutral ? 0.02 : 0.01)) return towards(hand, down, speed_now_);
    enter(Phase::Align, t);
    return std::nullopt;
  }

  // A moment behind the cube, lining up, as a person settles before pushing. Neutral also
  // moves onto this target's line (round from the bisector the first time), for at most a
  // second past the pause: the arm cannot always get all the way there low down. Then the
  // push (no velocity).
  std::optional<Eigen::Vector3d> line_up(const Contact& c, const World& world, double t) {
    const Eigen::Vector3d start(c.pre.x(), c.pre.y(), c.z_push);
    const double lining_up = t - phase_since_;
    const bool turning = (use_back_ && heading_error(world) > kTurned) ||
                         (turn_with_push_ > 0 && turn_error(world) > kTurned);
    const bool turning_now = turning && lining_up < pause_now_ + 1.5;
    if (lining_up < pause_now_ || turning_now ||
        (neutral_ && (c.hand - start).norm() > 0.006 && lining_up < pause_now_ + 1.0))
      return towards(c.hand, start, speed_now_);
    enter(Phase::Push, t);
    pushed_ = true;
    return std::nullopt;
  }

  Eigen::Vector3d press(Context& ctx, const std::vector<double>& g, double t) {
    const Eigen::Vector3d hand = tool_position(ctx.world());
    const Eigen::Vector3d sphere(g[Goal::kObjectX], g[Goal::kObjectY], g[Goal::kObjectZ]);
    const double r = g[Goal::kObjectSize] / 2;
    const Eigen::Vector3d above =
        sphere + Eigen::Vector3d(side_offset_ * 0.3, side_offset_ * 0.3, r + lift_);
    if (phase_ == Phase::Approach) {
      if ((hand - above).norm() < 0.012)
        enter(Phase::Align, t);
      else
        return towards(hand, above, speed_now_);
    }
    if (phase_ == Phase::Align) {
      if (t - phase_since_ >= pause_now_)
        enter(Phase::Push, t);
      else
        return towards(hand, above, speed_now_);
    }
    const Eigen::Vector3d pressed = sphere + Eigen::Vector3d(0, 0, r - press_depth_);
    return towards(hand, pressed, press_speed_now_);
  }

  double speed_ = 0, push_speed_ = 0, press_speed_ = 0, variation_ = 0;
  std::array<double, 2> reaction_{}, pause_{};
  double noise_ = 0, noise_tau_ = 1, path_spread_ = 0, push_height_ = 0, clearance_ = 0;
  double contact_offset_ = 0, lift_ = 0, press_depth_ = 0, smoothing_ = 0;
  double position_gain_ = 1;
  bool direct_ = false, neutral_ = false, back_ = false, either_ = false, around_ = false;
  double turn_with_push_ = 0;
  std::array<double, 2> back_along_{};
  double max_turn_ = 0;
  Eigen::Vector3d push_point_ = Eigen::Vector3d::Zero(), press_point_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d push_spread_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d tool_ = Eigen::Vector3d::Zero();  // the point steered this tick (palm frame)

  ArmTeacherSignals io_;

  double speed_now_ = 0, push_speed_now_ = 0, press_speed_now_ = 0;
  double reaction_now_ = 0, pause_now_ = 0, side_offset_ = 0, height_offset_ = 0;
  double along_now_ = 0;   // palm x: the part of the hand this attempt pushes with
  bool use_back_ = false;  // this push is with the back of the hand
  Eigen::Vector3d push_now_ = Eigen::Vector3d::Zero();  // this attempt's push point
  Eigen::Vector2d heading_ = Eigen::Vector2d::UnitX();  // contact: back, where the back faces
  Phase phase_ = Phase::Wait;
  double phase_since_ = 0;
  bool pushed_ = false;  // this attempt has begun a push (the neutral approach is over)
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d noise_state_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d orientation_ = Eigen::Matrix3d::Identity();       // held by the solver
  Eigen::Matrix3d rest_orientation_ = Eigen::Matrix3d::Identity();  // the palm's at the start
};

}  // namespace hebbsim::teachers

HEBBSIM_PLUGIN(hebbsim::teachers::Scripted, Teacher, "scripted",
               "demonstrator: Cartesian hand velocities like a SpaceNavigator user, through the "
               "hand Jacobian to the 6 arm joint velocities");
