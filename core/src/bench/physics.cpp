#include "bench/physics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <stdexcept>

#include "bench/bench.hpp"

namespace hebbsim {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The palm's Cartesian velocity over the scenario: down to cube height, forward through
// the cube, then a sideways sweep.
Eigen::Vector3d palm_velocity(double t, const World& world) {
  const double cube_z = -0.05 + 0.02;
  if (t < 2.0) return {0, 0, (cube_z - world.hand_pose().translation().z()) / 1.0};
  if (t < 6.0) return {-0.04, 0, 0};
  return {0.01, 0.05 * std::sin(2 * M_PI * (t - 6.0) / 4.0), 0};
}

}  // namespace

std::string default_scene_file() { return data_file("scenes/icub_table.yaml"); }

std::unique_ptr<SimWorld> make_physics_bench_world(const std::string& scene_file) {
  std::unique_ptr<SimWorld> world = make_world(scene_file);
  ObjectSpec cube;
  cube.name = "cube";
  cube.pose.translation() = Eigen::Vector3d(-0.31, -0.14, -0.05 + 0.02);
  world->add_object(cube);
  world->build();
  return world;
}

PhysicsRun run_physics_scenario(SimWorld& world, double seconds, double control_hz) {
  world.reset();
  std::vector<int> arm;  // the scene's commanded joints, each within its speed limit
  std::vector<double> max_speed;
  for (const ArmJoint& j : world.arm()) {
    arm.push_back(world.joint_index(j.joint));
    max_speed.push_back(j.max_speed * kDeg);
  }
  const Eigen::Vector3d cube_start = world.object_pose(0).translation();
  const double dt = 1.0 / control_hz;
  PhysicsRun run;
  const int ticks = static_cast<int>(std::lround(seconds * control_hz));
  for (int tick = 0; tick < ticks; ++tick) {
    const Eigen::MatrixXd J = world.hand_jacobian(arm).topRows(3);
    Eigen::VectorXd qd = J.transpose() * (J * J.transpose() + 1e-4 * Eigen::Matrix3d::Identity())
                                             .ldlt()
                                             .solve(palm_velocity(tick * dt, world));
    double over = 1;  // slowed down uniformly, as a teacher would
    for (size_t i = 0; i < arm.size(); ++i)
      over = std::max(over, std::abs(qd[static_cast<long>(i)]) / max_speed[i]);
    qd /= over;
    for (size_t i = 0; i < arm.size(); ++i)
      world.command_velocity(arm[i], qd[static_cast<long>(i)]);
    const double cpu0 = thread_cpu_seconds(), wall0 = seconds_now();
    world.step(dt);
    run.cpu_s += thread_cpu_seconds() - cpu0;
    run.wall_s += seconds_now() - wall0;
    if (!world.health().empty()) throw std::runtime_error("physics benchmark: " + world.health());
  }
  run.simulated_s = world.time();
  run.cube_moved_m = (world.object_pose(0).translation() - cube_start).norm();
  return run;
}

Figures bench_physics() {
  std::unique_ptr<SimWorld> world = make_physics_bench_world(default_scene_file());
  run_physics_scenario(*world, 1.0);  // warm up caches and the allocator
  const PhysicsRun run = run_physics_scenario(*world);
  return {{"physics_rtf", run.simulated_s / run.cpu_s},
          {"physics_rtf_wall", run.simulated_s / run.wall_s},
          {"physics_cube_moved_m", run.cube_moved_m}};
}

}  // namespace hebbsim
