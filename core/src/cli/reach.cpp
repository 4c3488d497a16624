// hebbsim reach EXPERIMENT: where at table height the arm can push the task's cube, and how
// it holds itself there. For each cube position on a grid and each of 8 push directions it
// solves the arm (position only, from the rest posture, within the joints' limits) for the
// teacher's push point behind the cube, and 3 cm further on (the cube pushed on by as much); the
// map says which pushes the arm can make, before a target layout is tried in a run. Kinematics
// only: no contacts.
#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <hebbsim/arm_solver.hpp>
#include <hebbsim/files.hpp>
#include <hebbsim/goal.hpp>
#include <hebbsim/signals.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "cli/common.hpp"
#include "report/plot.hpp"
#include "runner.hpp"

namespace hebbsim::cli {

namespace {

constexpr double kDeg = M_PI / 180;
constexpr int kDirections = 8;  // push directions, 45 deg apart, 0 = away from the robot (-x)

struct ReachArgs : ExperimentArgs {
  std::string out;
  std::vector<double> tool{0.07, 0, 0.010};  // the scripted teacher's push_point
  std::vector<double> x{-0.50, -0.15}, y{-0.40, 0.05};
  std::vector<std::string> hold;  // joints kept at their rest angle
  double step = 0.01, push_height = 0.015, gap = 0.022, on = 0.03, tolerance = 0.002;
};

// The arm's joints at a point `goal` for `tool` (palm frame), from `rest`: damped least
// squares on the position, pulled towards the rest posture in what the position leaves free;
// a joint at a limit that the step would push past is taken out and the rest solved again
// (as the teachers' ArmSolver does). Returns the distance left (m).
double solve_arm(const World& world, const std::vector<int>& joints,
                 const std::vector<std::pair<double, double>>& limits,
                 const std::vector<double>& rest, const Eigen::Vector3d& tool,
                 const Eigen::Vector3d& goal, std::vector<double>& q) {
  q = rest;
  const long n = static_cast<long>(joints.size());
  double error = 1e9;
  for (int iteration = 0; iteration < 400; ++iteration) {
    const World::HandAt at = world.hand_at(joints, q);
    const Eigen::Vector3d r = at.pose.linear() * tool;
    const Eigen::Vector3d e = goal - (at.pose.translation() + r);
    error = e.norm();
    if (error < 2e-4) break;
    const Eigen::MatrixXd full = ArmSolver::at_tool(at.jacobian, at.pose, tool).topRows(3);
    const Eigen::Vector3d step = e.norm() > 0.01 ? Eigen::Vector3d(e * 0.01 / e.norm()) : e;
    std::vector<bool> free(n, true);
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(n);
    for (int pass = 0; pass < n; ++pass) {
      Eigen::MatrixXd j = full;
      for (long k = 0; k < n; ++k)
        if (!free[k]) j.col(k).setZero();
      const Eigen::MatrixXd pinv =
          j.transpose() * (j * j.transpose() + 1e-4 * Eigen::Matrix3d::Identity()).inverse();
      Eigen::VectorXd toward_rest(n);
      for (long k = 0; k < n; ++k) toward_rest[k] = free[k] ? 0.05 * (rest[k] - q[k]) : 0;
      dq = pinv * step + (Eigen::MatrixXd::Identity(n, n) - pinv * j) * toward_rest;
      bool blocked = false;
      for (long k = 0; k < n; ++k)
        if (free[k] &&
            ((q[k] + dq[k] < limits[k].first && dq[k] < 0) ||
             (q[k] + dq[k] > limits[k].second && dq[k] > 0)) &&
            (q[k] <= limits[k].first + 1e-9 || q[k] >= limits[k].second - 1e-9))
          free[k] = false, blocked = true;
      if (!blocked) break;
    }
    for (long k = 0; k < n; ++k)
      q[k] = std::clamp(q[k] + (free[k] ? dq[k] : 0.0), limits[k].first, limits[k].second);
  }
  return error;
}

// The arm as the map solves it: the commanded joints, their limits (a held joint's range
// shut at its rest angle: the solver never moves it) and the rest posture.
struct Arm {
  std::vector<std::string> names;
  std::vector<int> joints;
  std::vector<std::pair<double, double>> limits;
  std::vector<double> rest;
  std::vector<bool> held;
};

Arm arm_at_rest(const World& world, const std::vector<std::string>& hold) {
  Arm arm;
  for (const ArmJoint& a : world.arm()) {
    arm.names.push_back(a.joint);
    arm.joints.push_back(world.joint_index(a.joint));
    arm.limits.push_back(world.joint_limits(arm.joints.back()));
    arm.rest.push_back(world.joint_angle(arm.joints.back()));
  }
  arm.held.assign(arm.joints.size(), false);
  for (const std::string& name : hold) {
    const auto j = std::find(arm.names.begin(), arm.names.end(), name) - arm.names.begin();
    if (j == static_cast<long>(arm.names.size()))
      throw ConfigError({"<command line: --hold>", 0, 0},
                        "'" + name + "' is not a joint of the arm's command layout");
    arm.held[j] = true;
    arm.limits[j] = {arm.rest[j], arm.rest[j]};
  }
  return arm;
}

struct Cell {
  int reachable = 0;                    // push directions (of kDirections) the arm can make
  std::vector<double> forward_degrees;  // the arm at the push away from the robot; empty: none
};

// The grid of cube positions (cells[iy][ix]) and reach.csv's text.
struct ReachMap {
  int nx = 0, ny = 0;
  std::vector<std::vector<Cell>> cells;
  std::string csv;
};

ReachMap map_pushes(const World& world, const Arm& arm, const ReachArgs& args,
                    const std::vector<double>& goal) {
  ReachMap m;
  m.nx = static_cast<int>(std::floor((args.x[1] - args.x[0]) / args.step + 1e-9)) + 1;
  m.ny = static_cast<int>(std::floor((args.y[1] - args.y[0]) / args.step + 1e-9)) + 1;
  if (m.nx < 2 || m.ny < 2)
    throw ConfigError({"<command line: --x/--y>", 0, 0}, "the ranges leave fewer than 2 x 2 cells");
  const Eigen::Vector3d tool(args.tool[0], args.tool[1], args.tool[2]);
  const double z = goal[Goal::kObjectZ] + args.push_height;
  const double behind = goal[Goal::kObjectSize] / 2 + args.gap;
  m.csv = "x,y,direction_deg,reachable,error_mm";
  for (const std::string& name : arm.names) m.csv += "," + name + "_deg";
  m.csv += "\n";
  m.cells.assign(m.ny, std::vector<Cell>(m.nx));
  std::vector<double> q;
  for (int iy = 0; iy < m.ny; ++iy)
    for (int ix = 0; ix < m.nx; ++ix) {
      const Eigen::Vector2d cube(args.x[0] + ix * args.step, args.y[0] + iy * args.step);
      for (int k = 0; k < kDirections; ++k) {
        const double a = k * 2 * M_PI / kDirections;
        const Eigen::Vector2d u(-std::cos(a), std::sin(a));  // 0: away, 90: to the right
        const Eigen::Vector2d pre = cube - u * behind, past = pre + u * args.on;
        // Pushed on first, then behind the cube: q is the posture there (reach.csv's).
        const double pushed_on =
            solve_arm(world, arm.joints, arm.limits, arm.rest, tool, {past.x(), past.y(), z}, q);
        const double error = std::max(pushed_on, solve_arm(world, arm.joints, arm.limits, arm.rest,
                                                           tool, {pre.x(), pre.y(), z}, q));
        const bool ok = error < args.tolerance;
        Cell& c = m.cells[iy][ix];
        c.reachable += ok;
        if (k == 0 && ok)
          for (double v : q) c.forward_degrees.push_back(v / kDeg);
        m.csv += fmt::format("{:.4f},{:.4f},{},{},{:.2f}", cube.x(), cube.y(),
                             k * 360 / kDirections, ok ? 1 : 0, 1000 * error);
        for (double v : q) m.csv += fmt::format(",{:.2f}", v / kDeg);
        m.csv += "\n";
      }
    }
  return m;
}

// One panel of the map seen from above, the robot below (rows from the nearest cube position
// up), blank where `value` is NaN; attempt 0's cube and the targets marked.
template <typename Value>
plot::Panel map_panel(const ReachMap& m, const ReachArgs& args, const std::vector<double>& g,
                      const std::string& title, Value value, const std::string& bar) {
  plot::Panel p;
  p.title = title, p.xlabel = "y (m, to the robot's right)";
  p.ylabel = "-x (m, away from the robot)";
  p.heat.z.assign(m.nx, std::vector<double>(m.ny, std::nan("")));
  for (int iy = 0; iy < m.ny; ++iy)
    for (int ix = 0; ix < m.nx; ++ix) p.heat.z[m.nx - 1 - ix][iy] = value(m.cells[iy][ix]);
  p.heat.xmin = p.xmin = args.y[0], p.heat.xmax = p.xmax = args.y[1];
  p.heat.ymin = p.ymin = -args.x[1], p.heat.ymax = p.ymax = -args.x[0];
  p.heat.sequential = true;  // a cell per box; the colours over the values there
  p.heat.colour_bar = bar;
  p.markers.push_back({g[Goal::kObjectY], -g[Goal::kObjectX], plot::Red, "cube (attempt 0)"});
  p.markers.push_back({g[Goal::kTargetY], -g[Goal::kTargetX], plot::Green, "targets", "■"});
  if (std::isfinite(g[Goal::kAvoidX]))
    p.markers.push_back({g[Goal::kAvoidY], -g[Goal::kAvoidX], plot::Green, "", "■"});
  return p;
}

// The directions the arm can push in, then each joint not held at the push away.
void draw_map(const ReachMap& m, const Arm& arm, const ReachArgs& args,
              const std::vector<double>& goal, const std::string& path) {
  plot::Figure figure;
  figure.columns = 2;
  figure.panels.push_back(map_panel(
      m, args, goal, fmt::format("push directions the arm can make (of {})", kDirections),
      [](const Cell& c) { return static_cast<double>(c.reachable); }, "directions"));
  for (size_t j = 0; j < arm.names.size(); ++j)
    if (!arm.held[j])
      figure.panels.push_back(map_panel(
          m, args, goal, arm.names[j] + " pushing away (deg)",
          [j](const Cell& c) {
            return c.forward_degrees.empty() ? std::nan("") : c.forward_degrees[j];
          },
          "deg"));
  figure.rows = static_cast<int>((figure.panels.size() + 1) / 2);
  figure.width = 1100, figure.height = 420 * figure.rows;
  plot::save_figure(figure, path);
}

}  // namespace

Action add_reach(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("reach",
                         "map where at table height the arm can push the experiment's cube, and in "
                         "which directions (reach.csv, reach.png)");
  auto args = std::make_shared<ReachArgs>();
  args->add_to(*cmd);
  cmd->add_option("--out", args->out, "the directory for reach.csv and reach.png")->required();
  cmd->add_option("--tool", args->tool, "the point of the hand that pushes (palm frame, m)")
      ->expected(3);
  cmd->add_option("--x", args->x, "the cube's x range (m, world frame: x backward)")->expected(2);
  cmd->add_option("--y", args->y, "the cube's y range (m, y to the robot's right)")->expected(2);
  cmd->add_option("--step", args->step, "the grid's spacing (m)")->check(CLI::Range(0.002, 0.1));
  cmd->add_option("--push-height", args->push_height,
                  "the push point's height above the cube's centre (m)");
  cmd->add_option("--hold", args->hold,
                  "an arm joint kept at its rest angle (repeatable): can the arm push without it?");
  cmd->add_option("--gap", args->gap,
                  "from the cube's face to the push point before a push (m; the scripted "
                  "teacher's contact_offset + clearance)");
  return [args]() {
    auto spec = args->load();
    if (!spec) return kExitBadInput;
    if (spec->scene.empty())
      throw ConfigError({args->file, 0, 0}, "the experiment has no scene to reach in");
    ScratchSession session(*spec, /*blank_images=*/true);
    session->preview(0);  // the world, the cube and the goal as attempt 0 begins
    const World& world = *session->world();
    const Signal* goal = session->bus().find(signals::kGoal);
    if (!goal || goal->values[Goal::kAction] != Goal::kPush)
      throw ConfigError({args->file, 0, 0},
                        "no task of the experiment publishes a cube to push (task.goal)");
    const Arm arm = arm_at_rest(world, args->hold);
    const ReachMap map = map_pushes(world, arm, *args, goal->values);
    std::filesystem::create_directories(args->out);
    write_file_atomically(args->out + "/reach.csv", map.csv);
    draw_map(map, arm, *args, goal->values, args->out + "/reach");
    std::cout << "wrote " << args->out << "/reach.csv and reach.png\n";
    return 0;
  };
}

}  // namespace hebbsim::cli
