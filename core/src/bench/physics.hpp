// The physics benchmark's scenario, shared by `hebbsim bench physics` and
// bench/bench_physics.cpp: 10 s of the left arm lowering to the table, pushing the 40 mm
// cube forward and sweeping across, joint-velocity commands at 20 Hz.
#pragma once

#include <memory>
#include <string>

#include "sim_world.hpp"

namespace hebbsim {

struct PhysicsRun {
  double simulated_s = 0;   // seconds of simulated time
  double cpu_s = 0;         // this thread's CPU time inside SimWorld::step
  double wall_s = 0;        // wall-clock time inside SimWorld::step
  double cube_moved_m = 0;  // how far the cube went (a push happened)
};

// A world from the scene file with the cube added and built.
std::unique_ptr<SimWorld> make_physics_bench_world(const std::string& scene_file);
// One attempt (reset first); only the physics steps are timed.
PhysicsRun run_physics_scenario(SimWorld& world, double seconds = 10.0, double control_hz = 20.0);
// scenes/icub_table.yaml, found by data_file() (bench.hpp).
std::string default_scene_file();

}  // namespace hebbsim
