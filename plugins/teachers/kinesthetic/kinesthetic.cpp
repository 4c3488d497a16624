// A scripted kinesthetic demonstrator, the paper's §V teacher, who moved the iCub's arm joints
// by hand. After a reaction time it looks at the scene (task.goal: the object and its
// target), picks a few hand positions — up, over the object's far side from the target, down
// beside it, along the push in short steps, off it — finds the arm posture for each (inverse
// kinematics on the world's forward kinematics, each from the last), and takes the joints
// from posture to posture together, on minimum-jerk profiles, as a person guiding an arm
// does: its commands are joint velocities, never a hand velocity. Every attempt varies the
// timing and the positions (from its seed) and adds smooth noise per joint. When the path is
// done and the object is not in its target, it plans again from where things are.
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <hebbsim/arm_teacher.hpp>
#include <hebbsim/goal.hpp>
#include <hebbsim/plugin.hpp>
#include <hebbsim/random.hpp>
#include <hebbsim/signals.hpp>
#include <string>
#include <vector>

namespace hebbsim::teachers {

namespace {

constexpr double kDeg = M_PI / 180;

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// Minimum-jerk time scaling: s(0) = 0, s(1) = 1, zero velocity and acceleration at both ends.
double min_jerk(double x) { return x * x * x * (10 - 15 * x + 6 * x * x); }
double min_jerk_rate(double x) { return 30 * x * x * (1 - x) * (1 - x); }

}  // namespace

class Kinesthetic : public Plugin {
 public:
  static std::vector<ParamSpec> parameters() {
    return ArmTeacherSignals::parameters({
        ParamSpec{"speed", ParamType::Double, "0.05",
                  "typical speed of the hand between postures when not pushing (m/s)"}
            .above(0),
        ParamSpec{"push_speed", ParamType::Double, "0.03", "typical hand speed while pushing (m/s)"}
            .above(0),
        ParamSpec{"variation", ParamType::Double, "0.2",
                  "per-attempt spread of those speeds: a factor drawn from [1 - v, 1 + v]"}
            .at_least(0)
            .below(1),
        ParamSpec{"reaction_s", ParamType::Doubles, "[0.2, 0.6]",
                  "[min, max] delay before the first movement (s)"}
            .at_least(0),
        ParamSpec{"pause_s", ParamType::Doubles, "[0.1, 0.3]",
                  "[min, max] pause between strokes (up and over, down, push, off) (s)"}
            .at_least(0),
        ParamSpec{"path_spread", ParamType::Double, "0.008",
                  "per-attempt random offset of the positions chosen (m)"}
            .at_least(0),
        ParamSpec{"noise", ParamType::Double, "0.6",
                  "standard deviation of the smooth (Ornstein-Uhlenbeck) noise on each joint's "
                  "velocity while moving (deg/s)"}
            .at_least(0),
        ParamSpec{"noise_tau_s", ParamType::Double, "0.5", "correlation time of that noise (s)"}
            .above(0),
        ParamSpec{"hold_gain", ParamType::Double, "3.0",
                  "1/s: how firmly the hand keeps the arm on its planned joint path"}
            .at_least(0),
        {"tool", ParamType::Doubles, "[0.01, 0, 0]",
         "the point of the hand (palm frame, m) placed beside the object and pushed with: "
         "the middle of the palm's inside"},
        {"face", ParamType::Doubles, "[0, 0, -1]",
         "the direction (palm frame) the pushing side of the hand faces: the palm's inside; "
         "it is turned towards the push"},
        ParamSpec{"contact_offset", ParamType::Double, "0.01",
                  "distance from the tool point to the hand's surface that meets the object (m)"}
            .at_least(0),
        ParamSpec{"clearance", ParamType::Double, "0.02",
                  "gap left between hand and object when coming down beside it (m)"}
            .at_least(0),
        {"push_height", ParamType::Double, "0.0",
         "height of the tool point above the object's centre while pushing (m)"},
        ParamSpec{"lift", ParamType::Double, "0.05",
                  "height above the object's top at which the hand travels over it (m)"}
            .at_least(0),
        ParamSpec{"push_step", ParamType::Double, "0.03",
                  "spacing of the postures along a push (m): the hand stays near the line"}
            .above(0),
        ParamSpec{"overshoot", ParamType::Double, "0.01",
                  "how far past the target's centre the push is aimed (m)"}
            .at_least(0),
        ParamSpec{"corrections", ParamType::Int, "2",
                  "how many times a push is planned again when the object missed its target"}
            .in(0, 100),
        ParamSpec{"orientation_weight", ParamType::Double, "0.05",
                  "weight of turning the hand's face towards the push in the inverse kinematics, "
                  "against placing the tool point (m per rad)"}
            .at_least(0),
    });
  }

  void configure(const Params& params, Context& ctx) override {
    io_.configure(params, ctx);
    speed_ = params.get_double("speed");
    push_speed_ = params.get_double("push_speed");
    variation_ = params.get_double("variation");
    reaction_ = read_range(params, "reaction_s");
    pause_ = read_range(params, "pause_s");
    path_spread_ = params.get_double("path_spread");
    noise_ = params.get_double("noise");
    noise_tau_ = params.get_double("noise_tau_s");
    hold_gain_ = params.get_double("hold_gain");
    const std::vector<double> tool = params.get_doubles("tool");
    if (tool.size() != 3) params.fail("tool", "must be [x, y, z] in the palm frame (m)");
    tool_ = {tool[0], tool[1], tool[2]};
    const std::vector<double> face = params.get_doubles("face");
    if (face.size() != 3 || !(Eigen::Vector3d(face[0], face[1], face[2]).norm() > 0))
      params.fail("face", "must be a direction [x, y, z] in the palm frame, not zero");
    face_ = Eigen::Vector3d(face[0], face[1], face[2]).normalized();
    contact_offset_ = params.get_double("contact_offset");
    clearance_ = params.get_double("clearance");
    push_height_ = params.get_double("push_height");
    lift_ = params.get_double("lift");
    push_step_ = params.get_double("push_step");
    overshoot_ = params.get_double("overshoot");
    corrections_ = static_cast<int>(params.get_int("corrections"));
    orientation_weight_ = params.get_double("orientation_weight");
  }

  void start(Context& ctx) override { io_.start(ctx); }

  void begin_attempt(Context& ctx) override {
    std::mt19937_64& rng = ctx.rng();
    auto factor = [&] { return uniform(rng, 1 - variation_, 1 + variation_); };
    speed_now_ = speed_ * factor();
    push_speed_now_ = push_speed_ * factor();
    reaction_now_ = uniform(rng, reaction_[0], reaction_[1]);
    strokes_.clear();
    stroke_ = 0;
    planned_ = 0;
    phase_ = Phase::Wait;
    noise_state_.assign(io_.solver().joints(), 0.0);
  }

  void step(Context& ctx) override {
    const double t = ctx.attempt().time_s, dt = 1.0 / ctx.rate_hz();
    const Signal* g = io_.goal(ctx);
    const bool have_goal =
        g && g->values[Goal::kAction] == Goal::kPush && std::isfinite(g->values[Goal::kObjectX]);
    std::vector<double> command(io_.solver().joints(), 0.0);
    if (have_goal && t >= reaction_now_) {
      if (in_target(g->values)) {
        phase_ = Phase::Done, strokes_.clear();
      } else if (stroke_ >= strokes_.size() && planned_ <= corrections_) {
        plan(ctx, g->values, t);
      }
      if (stroke_ < strokes_.size()) command = follow(ctx, t, dt);
    }
    io_.set(ctx, command, static_cast<int>(phase_));
  }

 private:
  enum class Phase { Wait = 0, Approach = 1, Align = 2, Push = 3, Done = 4 };

  // Joint postures passed through without stopping, from the stroke's start, reached at
  // `end_s` (min-jerk in time along the joint-space polyline).
  struct Stroke {
    Phase phase;
    std::vector<Eigen::VectorXd> postures;  // [0]: where the stroke starts
    std::vector<double> at;                 // fraction of the polyline's length at each
    double start_s = 0, end_s = 0;
  };

  bool in_target(const std::vector<double>& g) const {
    const Eigen::Vector2d object(g[Goal::kObjectX], g[Goal::kObjectY]);
    const Eigen::Vector2d target(g[Goal::kTargetX], g[Goal::kTargetY]);
    const Eigen::Vector2d area(g[Goal::kTargetHalfX], g[Goal::kTargetHalfY]);
    return ((object - target).cwiseAbs() - 0.6 * area).maxCoeff() <= 0;
  }

  Eigen::VectorXd angles_now(const World& world) const {
    Eigen::VectorXd q(static_cast<Eigen::Index>(io_.solver().joints()));
    for (size_t k = 0; k < io_.solver().joints(); ++k)
      q[static_cast<Eigen::Index>(k)] = world.joint_angle(io_.solver().joint_ids()[k]);
    return q;
  }

  // The posture (from `seed`) that puts the tool point at `target`, the hand's face turned
  // towards `facing`, within the joint limits: damped least squares on the world's
  // kinematics.
  Eigen::VectorXd posture_for(const World& world, const Eigen::VectorXd& seed,
                              const Eigen::Vector3d& target, const Eigen::Vector3d& facing) const {
    Eigen::VectorXd q = seed;
    const Eigen::Index n = q.size();
    std::vector<double> angles(static_cast<size_t>(n));
    for (int iteration = 0; iteration < 100; ++iteration) {
      Eigen::VectorXd::Map(angles.data(), n) = q;
      const World::HandAt hand = world.hand_at(io_.solver().joint_ids(), angles);
      const Eigen::Vector3d p = hand.pose * tool_;
      const Eigen::Vector3d error = target - p;
      const Eigen::Vector3d turn = (hand.pose.linear() * face_).cross(facing);
      if (error.norm() < 5e-4 && turn.norm() < 0.02) break;
      Eigen::MatrixXd a(6, n);
      a.topRows(3) = hand.jacobian.topRows(3) -
                     skew(p - hand.pose.translation()) * hand.jacobian.bottomRows(3);
      a.bottomRows(3) = orientation_weight_ * hand.jacobian.bottomRows(3);
      Eigen::VectorXd b(6);
      b << error, orientation_weight_ * turn;
      const Eigen::MatrixXd aat = a * a.transpose() + 1e-4 * Eigen::MatrixXd::Identity(6, 6);
      Eigen::VectorXd dq = a.transpose() * aat.ldlt().solve(b);
      if (dq.cwiseAbs().maxCoeff() > 0.2) dq *= 0.2 / dq.cwiseAbs().maxCoeff();
      q += dq;
      for (Eigen::Index k = 0; k < n; ++k)
        q[k] = std::clamp(q[k], io_.solver().limits()[static_cast<size_t>(k)].first,
                          io_.solver().limits()[static_cast<size_t>(k)].second);
    }
    return q;
  }

  // The strokes from where the arm is now to the object pushed into its target.
  void plan(Context& ctx, const std::vector<double>& g, double t) {
    ++planned_;
    strokes_.clear();
    stroke_ = 0;
    const World& world = ctx.world();
    std::mt19937_64& rng = ctx.rng();
    auto jitter = [&] { return uniform(rng, -path_spread_, path_spread_); };
    const Eigen::Vector3d object(g[Goal::kObjectX], g[Goal::kObjectY], g[Goal::kObjectZ]);
    // The aim: the target's centre, or, beside another target the object must not enter
    // first, the target's far side from that one.
    Eigen::Vector2d target(g[Goal::kTargetX], g[Goal::kTargetY]);
    const Eigen::Vector2d area(g[Goal::kTargetHalfX], g[Goal::kTargetHalfY]);
    const Eigen::Vector2d avoid(g[Goal::kAvoidX], g[Goal::kAvoidY]);
    if (avoid.allFinite()) {
      const Eigen::Vector2d away = (target - avoid).cwiseQuotient(area);
      const int axis = std::abs(away.x()) > std::abs(away.y()) ? 0 : 1;
      target[axis] += (away[axis] > 0 ? 0.5 : -0.5) * area[axis];
    }
    const double half = g[Goal::kObjectSize] / 2;
    Eigen::Vector2d to_target = target - object.head<2>();
    const double distance = to_target.norm();
    const Eigen::Vector2d u =
        distance > 1e-6 ? Eigen::Vector2d(to_target / distance) : Eigen::Vector2d(0, 1);
    const Eigen::Vector2d side(-u.y(), u.x());
    const Eigen::Vector3d facing(u.x(), u.y(), 0);
    const double contact = half + contact_offset_;
    const double z_push = object.z() + push_height_ + jitter();
    const double z_over = object.z() + half + lift_ + std::abs(jitter());
    const Eigen::Vector2d beside = object.head<2>() - u * (contact + clearance_) + side * jitter();
    const Eigen::Vector2d end = target + u * overshoot_ - u * contact + side * jitter();

    const Eigen::Vector3d hand = world.hand_pose() * tool_;
    Eigen::VectorXd q = angles_now(world);
    Eigen::Vector3d point = hand;  // where the tool point is planned to be
    double clock = t;
    auto add = [&](Phase phase, const std::vector<Eigen::Vector3d>& points, double speed) {
      Stroke s{phase, {q}, {0.0}, clock, clock};
      double length = 0, cartesian = 0;
      for (const Eigen::Vector3d& p : points) {
        q = posture_for(world, q, p, facing);
        length += (q - s.postures.back()).norm();
        cartesian += (p - point).norm();
        point = p;
        s.postures.push_back(q);
        s.at.push_back(length);
      }
      for (double& a : s.at) a = length > 0 ? a / length : 1;
      // As long as the hand needs at this speed, and no joint over 90 % of its limit at the
      // profile's peak (1.875 x the mean rate).
      double duration = std::max(0.3, cartesian / speed);
      for (size_t k = 0; k < io_.solver().joints(); ++k) {
        const auto kk = static_cast<Eigen::Index>(k);
        const double travel = std::abs(s.postures.back()[kk] - s.postures.front()[kk]) / kDeg;
        duration = std::max(duration, 1.875 * travel / (0.9 * io_.solver().max_speed()[k]));
      }
      s.end_s = clock + duration;
      clock = s.end_s + uniform(rng, pause_[0], pause_[1]);
      strokes_.push_back(std::move(s));
    };
    // Up, unless the hand is above the travel height already, and over to beside the object.
    std::vector<Eigen::Vector3d> over;
    if (hand.z() < z_over) over.push_back({hand.x(), hand.y(), z_over});
    over.push_back({beside.x(), beside.y(), z_over});
    add(Phase::Approach, over, speed_now_);
    add(Phase::Align, {{beside.x(), beside.y(), z_push}}, speed_now_);
    std::vector<Eigen::Vector3d> push;
    const double push_length = (end - beside).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(push_length / push_step_)));
    for (int i = 1; i <= steps; ++i) {
      const Eigen::Vector2d p = beside + (end - beside) * (static_cast<double>(i) / steps);
      push.push_back({p.x(), p.y(), z_push});
    }
    add(Phase::Push, push, push_speed_now_);
    const Eigen::Vector2d off = end - u * 0.02;
    add(Phase::Done, {{off.x(), off.y(), z_push}, {off.x(), off.y(), z_over}}, speed_now_);
  }

  // The joint velocities (deg/s) that follow the current stroke at time t.
  std::vector<double> follow(Context& ctx, double t, double dt) {
    while (stroke_ < strokes_.size() && t > strokes_[stroke_].end_s) ++stroke_;
    const size_t n = io_.solver().joints();
    std::vector<double> command(n, 0.0);
    if (stroke_ >= strokes_.size()) return command;
    const Stroke& s = strokes_[stroke_];
    if (t < s.start_s) return command;  // a pause between strokes
    phase_ = s.phase;
    const double duration = s.end_s - s.start_s, x = (t - s.start_s) / duration;
    const double progress = min_jerk(x), rate = min_jerk_rate(x) / duration;
    size_t i = 1;
    while (i + 1 < s.at.size() && s.at[i] < progress) ++i;
    const double span = std::max(s.at[i] - s.at[i - 1], 1e-9);
    const Eigen::VectorXd leg = s.postures[i] - s.postures[i - 1];
    const Eigen::VectorXd reference =
        s.postures[i - 1] + leg * std::clamp((progress - s.at[i - 1]) / span, 0.0, 1.0);
    const Eigen::VectorXd velocity = leg / span * rate;
    const Eigen::VectorXd q = angles_now(ctx.world());
    const double decay = std::exp(-dt / noise_tau_);
    for (size_t k = 0; k < n; ++k) {
      const auto kk = static_cast<Eigen::Index>(k);
      noise_state_[k] =
          decay * noise_state_[k] + noise_ * std::sqrt(1 - decay * decay) * gaussian(ctx.rng());
      const double v = (velocity[kk] + hold_gain_ * (reference[kk] - q[kk])) / kDeg;
      command[k] = std::clamp(v + noise_state_[k], -io_.solver().max_speed()[k],
                              io_.solver().max_speed()[k]);
    }
    return command;
  }

  ArmTeacherSignals io_;
  double speed_ = 0, push_speed_ = 0, variation_ = 0;
  std::array<double, 2> reaction_{}, pause_{};
  double path_spread_ = 0, noise_ = 0, noise_tau_ = 1, hold_gain_ = 0;
  Eigen::Vector3d tool_ = Eigen::Vector3d::Zero();
  double contact_offset_ = 0, clearance_ = 0, push_height_ = 0, lift_ = 0, push_step_ = 0.03;
  double overshoot_ = 0, orientation_weight_ = 0;
  int corrections_ = 0;
  Eigen::Vector3d face_ = -Eigen::Vector3d::UnitZ();

  double speed_now_ = 0, push_speed_now_ = 0, reaction_now_ = 0;
  std::vector<Stroke> strokes_;
  size_t stroke_ = 0;
  int planned_ = 0;
  Phase phase_ = Phase::Wait;
  std::vector<double> noise_state_;
};

}  // namespace hebbsim::teachers

HEBBSIM_PLUGIN(hebbsim::teachers::Kinesthetic, Teacher, "kinesthetic",
               "demonstrator that moves the arm's joints (kinesthetic teaching, the paper's "
               "§V): joint-space strokes between postures found by inverse kinematics");
