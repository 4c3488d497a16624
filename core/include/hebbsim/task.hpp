// Pieces that tasks share: the table they put things on, a start square, target areas
// (judged, drawn as markers), the balanced choice of variants, rest detection, parking
// objects out of sight in phases that do not run a task, and the hypotheses signal. The
// bundled tasks are built from them (hebbsim/pushing_task.hpp is object pushing whole).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <hebbsim/bus.hpp>
#include <hebbsim/export.hpp>
#include <hebbsim/params.hpp>
#include <hebbsim/plugin.hpp>
#include <hebbsim/world.hpp>
#include <random>
#include <string>
#include <vector>

namespace hebbsim::tasks {

// The table top as the tasks assume it (it must match the scene; the scene owns the
// physical table): an axis-aligned rectangle in the horizontal plane at height top_z.
struct Table {
  Eigen::Vector2d center{-0.30, 0.0};
  Eigen::Vector2d size{0.40, 0.70};  // extent along x, along y
  double top_z = -0.05;

  // Whether a point lies on the table top with at least `margin` to every edge.
  bool contains(const Eigen::Vector2d& p, double margin = 0.0) const {
    Eigen::Vector2d d = (p - center).cwiseAbs();
    return d.x() <= size.x() / 2 - margin && d.y() <= size.y() / 2 - margin;
  }

  // table_center, table_size, table_top_z, and reading them back.
  HEBBSIM_API static std::vector<ParamSpec> parameters();
  HEBBSIM_API static Table read(const Params& params);
};

// [x, y] in metres, or a ConfigError at the node.
HEBBSIM_API Eigen::Vector2d read_xy(const Node& node, const std::string& what);

// A d x d square the object's centre starts in, sampled uniformly per attempt.
struct StartSquare {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double side = 0;

  HEBBSIM_API Eigen::Vector2d sample(std::mt19937_64& rng) const;
  bool overlaps(const Eigen::Vector2d& area_center, const Eigen::Vector2d& half) const {
    return ((area_center - center).cwiseAbs() - half - Eigen::Vector2d::Constant(side / 2))
               .maxCoeff() < 0;
  }
};

// Named rectangular areas on the table, all of one size (the targets of object pushing):
// where an object's centre counts as "in" an area, and green markers that show them.
class HEBBSIM_API TargetAreas {
 public:
  TargetAreas() = default;
  // `areas`: a map name -> [x, y] centre. Each area (half extents `half`) must lie on the
  // table and overlap no other; errors point at the offending entry.
  TargetAreas(const Node& areas, const Eigen::Vector2d& half, const Table& table);

  int size() const { return static_cast<int>(centers_.size()); }
  const std::string& name(int i) const { return names_.at(i); }
  const std::vector<std::string>& names() const { return names_; }
  const Eigen::Vector2d& center(int i) const { return centers_.at(i); }
  const Eigen::Vector2d& half() const { return half_; }
  bool inside(const Eigen::Vector2d& p, int i) const {
    return ((p - centers_[i]).cwiseAbs() - half_).maxCoeff() <= 0;
  }
  int area_of(const Eigen::Vector2d& p) const;  // the first area holding p, or -1
  // The area nearest to area i (where an object must not end up), or -1 with one area.
  int nearest_other(int i) const;
  // task.goal values (hebbsim/goal.hpp) for pushing world object `object`, of size `size`,
  // now centred at `at`, into area `target` (its centre then at height `target_z`), away
  // from the nearest other area (at the table top `top_z`).
  std::vector<double> push_goal(int target, int object, const Eigen::Vector3d& at, double size,
                                double target_z, double top_z) const;

  // Thin green markers of the areas, just above the table: visual only.
  std::vector<int> add_markers(World& world, const std::string& prefix, const Table& table) const;
  Eigen::Isometry3d marker_pose(int i, const Table& table) const;

 private:
  std::vector<std::string> names_;
  std::vector<Eigen::Vector2d> centers_;
  Eigen::Vector2d half_ = Eigen::Vector2d::Zero();
};

// Picks one of n variants per attempt. "balanced": every block of n attempts holds each
// variant once, in shuffled order (so 40 attempts give 20/20 with two targets);
// "random": independent draws; "cycle": 0, 1, ..., n-1, 0, ...
// With `allowed` (indices; empty: all n) it picks among those only, as if they were all;
// a different set than the last starts a fresh block or cycle.
class HEBBSIM_API VariantChooser {
 public:
  enum class Mode { Balanced, Random, Cycle };
  static Mode parse(const Params& params, const std::string& name);  // fails at the param

  VariantChooser(Mode mode = Mode::Balanced, int n = 1) : mode_(mode), n_(n) {}
  int next(std::mt19937_64& rng, const std::vector<int>& allowed = {});

 private:
  Mode mode_;
  int n_;
  int count_ = 0;
  std::vector<int> pool_;  // the variants of the current block or cycle
  std::vector<int> block_;
};

// The variants the attempt's phase lets this task choose among (`phases.P.variants`), as
// indices into `offered` (what the task gave Context::offers_variants); empty: all of them.
HEBBSIM_API std::vector<int> allowed_variants(const Context& ctx,
                                              const std::vector<std::string>& offered);

// Declares that an object has come to rest once its speed (from pose differences at the
// task's rate) stayed below `speed` for `duration` seconds.
class RestDetector {
 public:
  RestDetector(double speed = 0.005, double duration = 0.3) : speed_(speed), duration_(duration) {}

  void reset(const Eigen::Vector3d& p) {
    last_ = p;
    still_s_ = 0;
    started_ = true;
  }
  // Feed the position every step (dt seconds apart); true once at rest.
  bool update(const Eigen::Vector3d& p, double dt) {
    if (!started_) reset(p);
    double v = (p - last_).norm() / dt;
    last_ = p;
    still_s_ = v < speed_ ? still_s_ + dt : 0.0;
    return still_s_ >= duration_ - 1e-9;
  }

 private:
  double speed_, duration_;
  Eigen::Vector3d last_ = Eigen::Vector3d::Zero();
  double still_s_ = 0;
  bool started_ = false;
};

inline Eigen::Isometry3d translation(const Eigen::Vector3d& p) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = p;
  return pose;
}

// Where a task that the phase does not run puts an object: far below the floor, out of
// every camera's sight; objects `slot` apart never touch. An object with mass needs a place
// to rest instead (e.g. the floor behind the robot).
inline Eigen::Isometry3d parked(int slot) { return translation({0.0, 0.5 * slot, -20.0}); }
HEBBSIM_API void park(World& world, const std::vector<int>& objects);  // each at parked(id)

// task.hypotheses-style signal: one 0/1 channel per target (35 neurons each, Eq. 4),
// named after the targets; `active` is the one at 1, or -1 for none.
HEBBSIM_API Signal hypotheses(const std::vector<std::string>& targets, int active = -1);

// The arbiter's control.stopped (hebbsim/signals.hpp) is set; false when nothing publishes it.
HEBBSIM_API bool robot_stopped(const Bus& bus);
// The attempt has reached its time limit: the protocol's (AttemptInfo::time_limit_s), or
// else the task's own `own_limit_s`.
inline bool out_of_time(const AttemptInfo& attempt, double own_limit_s) {
  const double limit = attempt.time_limit_s > 0 ? attempt.time_limit_s : own_limit_s;
  return attempt.time_s >= limit - 1e-9;
}

// Metres for attempts.csv, to 0.1 mm.
HEBBSIM_API std::string metres(double v);

}  // namespace hebbsim::tasks
