// Pieces the bundled task plugins share (header-only, compiled into each plugin): the
// table they put things on, seeded draws, the balanced choice of targets, rest detection,
// and the task.goal signal the scripted teacher reads.
#pragma once

#include <hebbsim/plugin.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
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
};

inline std::vector<ParamSpec> table_parameters() {
  return {
      {"table_center", ParamType::Doubles, "[-0.30, 0.0]",
       "centre [x, y] of the table top in the root frame (m); must match the scene"},
      {"table_size", ParamType::Doubles, "[0.40, 0.70]",
       "extent [along x, along y] of the table top (m); must match the scene"},
      {"table_top_z", ParamType::Double, "-0.05", "height of the table top (m); must match the scene"},
  };
}

inline Eigen::Vector2d read_xy(const Node& node, const std::string& what) {
  std::vector<double> v = node.as_doubles();
  if (v.size() != 2 || !std::isfinite(v[0]) || !std::isfinite(v[1]))
    throw ConfigError(node.where(), what + " must be [x, y] in metres");
  return {v[0], v[1]};
}

inline Table read_table(const Params& params) {
  Table table;
  table.center = read_xy(params.node("table_center"), "table_center");
  table.size = read_xy(params.node("table_size"), "table_size");
  if (table.size.x() <= 0 || table.size.y() <= 0)
    params.fail("table_size", "both extents must be > 0");
  table.top_z = params.get_double("table_top_z");
  return table;
}

// A uniform draw in [lo, hi) from the top 53 bits: the same on every standard library
// (std::uniform_real_distribution is not specified bit for bit).
inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// An index in [0, n), unbiased, portable.
inline int uniform_index(std::mt19937_64& rng, int n) {
  const std::uint64_t range = static_cast<std::uint64_t>(n);
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % range;
  std::uint64_t r;
  do r = rng(); while (r >= limit);
  return static_cast<int>(r % range);
}

// Picks one of n variants per attempt. "balanced": every block of n attempts holds each
// variant once, in shuffled order (so 40 attempts give 20/20 with two targets);
// "random": independent draws; "cycle": 0, 1, ..., n-1, 0, ...
class VariantChooser {
 public:
  enum class Mode { Balanced, Random, Cycle };

  static Mode parse(const Params& params, const std::string& name) {
    const std::string& s = params.get_string(name);
    if (s == "balanced") return Mode::Balanced;
    if (s == "random") return Mode::Random;
    if (s == "cycle") return Mode::Cycle;
    params.fail(name, "'" + s + "' is not one of balanced, random, cycle");
  }

  VariantChooser(Mode mode, int n) : mode_(mode), n_(n) {}

  int next(std::mt19937_64& rng) {
    switch (mode_) {
      case Mode::Random: return uniform_index(rng, n_);
      case Mode::Cycle: return count_++ % n_;
      case Mode::Balanced: break;
    }
    if (block_.empty()) {
      block_.resize(n_);
      std::iota(block_.begin(), block_.end(), 0);
      for (int i = n_ - 1; i > 0; --i) std::swap(block_[i], block_[uniform_index(rng, i + 1)]);
    }
    int v = block_.back();
    block_.pop_back();
    return v;
  }

 private:
  Mode mode_;
  int n_;
  int count_ = 0;
  std::vector<int> block_;
};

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
  // Feed the position every tick (dt seconds apart); true once at rest.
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

// The task.goal signal: what a scripted teacher needs to know about this attempt.
// Not meant for networks (neurons = 0 on every channel).
namespace goal {
inline constexpr const char* kSignal = "task.goal";
enum Action { kPush = 0, kPress = 1 };
// Channel order.
enum Index {
  kAction = 0,  // Action
  kObject,      // world object id: the cube to push, the sphere to press
  kObjectX, kObjectY, kObjectZ,  // its centre now (m)
  kObjectSize,                   // cube edge or sphere diameter (m)
  kTargetX, kTargetY, kTargetZ,  // where the object's centre must go (push), or = object
  kTargetHalfX, kTargetHalfY,    // half extents of the success area (push), or 0
  kAvoidX, kAvoidY, kAvoidZ,     // the red button, or the nearest wrong target; NaN if none
  kCount
};

inline Signal make_signal() {
  static const char* names[kCount] = {"action",        "object",        "object_x",
                                      "object_y",      "object_z",      "object_size",
                                      "target_x",      "target_y",      "target_z",
                                      "target_half_x", "target_half_y", "avoid_x",
                                      "avoid_y",       "avoid_z"};
  Signal s;
  for (int i = 0; i < kCount; ++i) {
    Channel c;
    c.name = names[i];
    c.min = -1;
    c.max = 1;
    c.neurons = 0;
    c.unit = (i == kAction || i == kObject) ? "" : "m";
    s.channels.push_back(c);
  }
  s.values.assign(kCount, std::nan(""));
  return s;
}
}  // namespace goal

// task.hypotheses: one 0/1 channel per target, named after the targets.
inline Signal make_hypotheses(const std::vector<std::string>& targets) {
  Signal s;
  for (const std::string& t : targets) s.channels.push_back({t, 0.0, 1.0, 35, ""});
  s.values.assign(targets.size(), 0.0);
  return s;
}

inline std::vector<double> one_hot(int index, int n) {
  std::vector<double> v(n, 0.0);
  v[index] = 1.0;
  return v;
}

// Metres for attempts.csv, to 0.1 mm.
inline std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

inline Eigen::Isometry3d translation(const Eigen::Vector3d& p) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = p;
  return pose;
}

// Where a task that the phase does not run puts its objects: far below the floor, out of
// every camera's sight; each object `slot` apart so parked objects never touch.
inline Eigen::Isometry3d parked(int slot) {
  return translation({0.0, 0.5 * slot, -20.0});
}

}  // namespace hebbsim::tasks
