#include <algorithm>
#include <cmath>
#include <cstdio>
#include <hebbsim/goal.hpp>
#include <hebbsim/random.hpp>
#include <hebbsim/signals.hpp>
#include <hebbsim/task.hpp>
#include <numeric>

namespace hebbsim {

Signal Goal::signal() {
  static const char* names[kCount] = {"action",   "object",        "object_x",      "object_y",
                                      "object_z", "object_size",   "target_x",      "target_y",
                                      "target_z", "target_half_x", "target_half_y", "avoid_x",
                                      "avoid_y",  "avoid_z"};
  Signal s;
  for (int i = 0; i < kCount; ++i)
    s.channels.push_back({names[i], -1, 1, 0, (i == kAction || i == kObject) ? "" : "m"});
  s.values = none();
  return s;
}

namespace tasks {

std::vector<ParamSpec> Table::parameters() {
  return {
      {"table_center", ParamType::Doubles, "[-0.30, 0.0]",
       "centre [x, y] of the table top in the root frame (m); must match the scene"},
      ParamSpec{"table_size", ParamType::Doubles, "[0.40, 0.70]",
                "extent [along x, along y] of the table top (m); must match the scene"}
          .above(0),
      {"table_top_z", ParamType::Double, "-0.05",
       "height of the table top (m); must match the scene"},
  };
}

Table Table::read(const Params& params) {
  Table table;
  table.center = read_xy(params.node("table_center"), "table_center");
  table.size = read_xy(params.node("table_size"), "table_size");
  table.top_z = params.get_double("table_top_z");
  return table;
}

Eigen::Vector2d read_xy(const Node& node, const std::string& what) {
  std::vector<double> v = node.as_doubles();
  if (v.size() != 2 || !std::isfinite(v[0]) || !std::isfinite(v[1]))
    throw ConfigError(node.where(), what + " must be [x, y] in metres");
  return {v[0], v[1]};
}

Eigen::Vector2d StartSquare::sample(std::mt19937_64& rng) const {
  // y is drawn first: the order of the first releases (seeds keep their meaning).
  const double y = uniform(rng, -side / 2, side / 2);
  const double x = uniform(rng, -side / 2, side / 2);
  return center + Eigen::Vector2d(x, y);
}

TargetAreas::TargetAreas(const Node& areas, const Eigen::Vector2d& half, const Table& table)
    : half_(half) {
  if (!areas.is_map() || areas.entries().empty())
    throw ConfigError(areas.where(),
                      "targets must be a map name -> [x, y] with at least one entry");
  for (const auto& [name, value] : areas.entries()) {
    const Eigen::Vector2d t = read_xy(value, "target '" + name + "'");
    if (!table.contains(t, 0) || !table.contains(t + half_, 0) || !table.contains(t - half_, 0))
      throw ConfigError(value.where(), "target '" + name + "' area is not on the table");
    for (size_t i = 0; i < names_.size(); ++i)
      if (((t - centers_[i]).cwiseAbs() - 2 * half_).maxCoeff() < 0)
        throw ConfigError(value.where(), "target '" + name + "' overlaps target '" + names_[i] +
                                             "': they must be distinct");
    names_.push_back(name);
    centers_.push_back(t);
  }
}

int TargetAreas::area_of(const Eigen::Vector2d& p) const {
  for (int i = 0; i < size(); ++i)
    if (inside(p, i)) return i;
  return -1;
}

int TargetAreas::nearest_other(int i) const {
  int best = -1;
  double nearest = INFINITY;
  for (int k = 0; k < size(); ++k) {
    const double distance = (centers_[k] - centers_[i]).norm();
    if (k == i || distance >= nearest) continue;
    nearest = distance;
    best = k;
  }
  return best;
}

std::vector<double> TargetAreas::push_goal(int target, int object, const Eigen::Vector3d& at,
                                           double size, double target_z, double top_z) const {
  std::vector<double> g = Goal::none();
  g[Goal::kAction] = Goal::kPush;
  g[Goal::kObject] = object;
  g[Goal::kObjectX] = at.x();
  g[Goal::kObjectY] = at.y();
  g[Goal::kObjectZ] = at.z();
  g[Goal::kObjectSize] = size;
  g[Goal::kTargetX] = center(target).x();
  g[Goal::kTargetY] = center(target).y();
  g[Goal::kTargetZ] = target_z;
  g[Goal::kTargetHalfX] = half_.x();
  g[Goal::kTargetHalfY] = half_.y();
  if (const int avoid = nearest_other(target); avoid >= 0) {
    g[Goal::kAvoidX] = center(avoid).x();
    g[Goal::kAvoidY] = center(avoid).y();
    g[Goal::kAvoidZ] = top_z;
  }
  return g;
}

namespace {
constexpr double kMarkerThickness = 0.002;
}

Eigen::Isometry3d TargetAreas::marker_pose(int i, const Table& table) const {
  // Just above the table top, so the renderer never fights over the same depth.
  return translation(
      {centers_[i].x(), centers_[i].y(), table.top_z + kMarkerThickness / 2 + 0.0005});
}

std::vector<int> TargetAreas::add_markers(World& world, const std::string& prefix,
                                          const Table& table) const {
  std::vector<int> ids;
  for (int i = 0; i < size(); ++i) {
    ObjectSpec marker;
    marker.name = prefix + names_[i];
    marker.shape = Shape::Box;
    marker.size = {2 * half_.x(), 2 * half_.y(), kMarkerThickness};
    marker.rgba = {0, 0.8f, 0, 1};
    marker.fixed = true;
    marker.collides = false;
    marker.pose = marker_pose(i, table);
    ids.push_back(world.add_object(marker));
  }
  return ids;
}

VariantChooser::Mode VariantChooser::parse(const Params& params, const std::string& name) {
  const std::string& s = params.get_string(name);
  if (s == "balanced") return Mode::Balanced;
  if (s == "random") return Mode::Random;
  if (s == "cycle") return Mode::Cycle;
  params.fail(name, "'" + s + "' is not one of balanced, random, cycle");
}

int VariantChooser::next(std::mt19937_64& rng, const std::vector<int>& allowed) {
  std::vector<int> pool = allowed;
  if (pool.empty()) {
    pool.resize(n_);
    std::iota(pool.begin(), pool.end(), 0);
  }
  if (pool != pool_) {
    pool_ = std::move(pool);
    count_ = 0;
    block_.clear();
  }
  const int n = static_cast<int>(pool_.size());
  switch (mode_) {
    case Mode::Random:
      return pool_[uniform_index(rng, n)];
    case Mode::Cycle:
      return pool_[count_++ % n];
    case Mode::Balanced:
      break;
  }
  if (block_.empty()) {
    block_ = pool_;
    for (int i = n - 1; i > 0; --i) std::swap(block_[i], block_[uniform_index(rng, i + 1)]);
  }
  const int v = block_.back();
  block_.pop_back();
  return v;
}

std::vector<int> allowed_variants(const Context& ctx, const std::vector<std::string>& offered) {
  std::vector<int> allowed;
  const std::vector<std::string>* names = ctx.attempt().variants_of(ctx.instance());
  if (!names) return allowed;
  for (const std::string& name : *names) {
    auto it = std::find(offered.begin(), offered.end(), name);
    if (it == offered.end())
      throw std::invalid_argument("the phase names variant '" + name + "', which task '" +
                                  ctx.instance() + "' does not offer");
    allowed.push_back(static_cast<int>(it - offered.begin()));
  }
  return allowed;
}

bool robot_stopped(const Bus& bus) {
  const Signal* stopped = bus.find(signals::kStopped);
  return stopped && stopped->values[0] > 0.5;
}

void park(World& world, const std::vector<int>& objects) {
  for (int id : objects) world.set_object_pose(id, parked(id));
}

Signal hypotheses(const std::vector<std::string>& targets, int active) {
  Signal s;
  for (const std::string& t : targets) s.channels.push_back({t, 0.0, 1.0, 35, ""});
  s.values.assign(targets.size(), 0.0);
  if (active >= 0) s.values.at(active) = 1.0;
  return s;
}

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

}  // namespace tasks
}  // namespace hebbsim
