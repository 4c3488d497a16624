// Each teacher alone succeeds at every task (tests/tables/tasks_closed_loop.csv), closed
// loop through the kinematic world or the Simbody world (column `world`), run by the
// scheduler of every run (the test kit) with the arbiter and the arm's actuator.
// HEBBSIM_ATTEMPTS=200 runs the full count; HEBBSIM_TRACE=1 prints every tick.
#include <gtest/gtest.h>

#include <cstdlib>
#include <hebbsim/signals.hpp>
#include <iostream>
#include <map>

#include "csv_table.hpp"
#include "kinematic_world.hpp"
#include "kit.hpp"
#include "sim_world.hpp"

namespace hebbsim::testing {
namespace {

struct Figures {
  int successes = 0, attempts = 0;
  double duration = 0, first_motion = 0;
  int moved = 0;
  std::map<std::string, int> reasons, targets, target_successes;
};

// The row's task and teacher as a run has them: the arbiter (the teacher acts throughout),
// the arm's actuator, the scene's physics rate and the control rate, one attempt after the
// other until a verdict or the time limit.
Figures run_row(const CsvRow& row, int attempts) {
  std::unique_ptr<SchedulerWorld> world;
  if (row.str("world") == "simbody")
    world = make_world(HEBBSIM_SOURCE_DIR "/scenes/icub_table.yaml");
  else
    world = std::make_unique<KinematicWorld>();
  TestRun run(world.get(), {static_cast<std::uint64_t>(row.integer("seed")), 1000, 20});
  add_plugin(run, row.str("task"), row.str("task"), row.text("params"));
  if (row.integer("sphere")) add_plugin(run, "random_sphere", "sphere");
  add_plugin(run, row.str("teacher"), "teacher", row.text("teacher_params"));
  add_plugin(run, "takeover", "arbiter", "{robot: '', stop: ''}");  // no network
  add_plugin(run, "joint_velocity", "arm");
  PhaseSpec demo = phase("demo");
  demo.attempts = attempts;
  run.set_phases({demo});
  run.start();
  // The cube or the cup is object 0.
  const int watch = row.str("task") == "object_pushing" || row.str("task") == "cup_moving" ? 0 : -1;
  const bool trace = std::getenv("HEBBSIM_TRACE") != nullptr;
  Figures f;
  for (int i = 0; i < attempts; ++i) {
    run.begin();
    Eigen::Vector3d start = Eigen::Vector3d::Zero();
    if (watch >= 0) start = world->object_pose(watch).translation();
    double first_motion = -1;
    while (run.tick(50)) {  // control tick by control tick: the world is up to date here
      const double t = run.attempt_info().time_s;
      if (watch >= 0 && first_motion < 0 &&
          (world->object_pose(watch).translation() - start).norm() > 0.005)
        first_motion = t;
      if (trace) {  // one line per tick: time, phase, palm, cube, command
        std::cout << run.attempt_info().number << " " << t << " phase "
                  << run.bus().get("teacher.phase").values[0] << " palm "
                  << world->hand_pose().translation().transpose() << " obj0 "
                  << world->object_pose(0).translation().transpose() << " cmd";
        for (double v : run.bus().get(signals::kTeacherCommand).values) std::cout << " " << v;
        std::cout << "\n";
      }
    }
    const TestRun::Attempt out = run.end();
    ++f.attempts;
    f.successes += out.success;
    f.duration += out.duration_s;
    if (first_motion >= 0) {
      f.first_motion += first_motion;
      ++f.moved;
    }
    ++f.reasons[out.reason];
    ++f.targets[out.annotation("target")];
    f.target_successes[out.annotation("target")] += out.success;
  }
  return f;
}

class TeacherClosedLoop : public ::testing::TestWithParam<CsvRow> {};

TEST_P(TeacherClosedLoop, SucceedsAlmostAlways) {
  const CsvRow& row = GetParam();
  const char* env = std::getenv("HEBBSIM_ATTEMPTS");
  const int attempts = env ? std::atoi(env) : row.integer("attempts");
  Figures f = run_row(row, attempts);
  std::cout << row.str("name") << ": " << f.successes << "/" << f.attempts << " successes, mean "
            << f.duration / f.attempts << " s";
  if (f.moved) std::cout << ", cube moving from " << f.first_motion / f.moved << " s on average";
  std::cout << "\n";
  for (auto& [target, n] : f.targets)
    std::cout << "  target " << target << ": " << f.target_successes[target] << "/" << n << "\n";
  for (auto& [reason, n] : f.reasons) std::cout << "  " << n << " x " << reason << "\n";
  EXPECT_GE(f.successes, row.num("min_success") * f.attempts) << "at line " << row.line();
  // Per target a little slack: 40 attempts are 20 per target, where one miss is 5 %.
  for (auto& [target, n] : f.targets)
    EXPECT_GE(f.target_successes[target], (row.num("min_success") - 0.05) * n) << target;
  EXPECT_EQ(f.targets.size(), 2u) << "both targets must come up";
}

INSTANTIATE_TEST_SUITE_P(
    Rows, TeacherClosedLoop,
    ::testing::ValuesIn(read_table(HEBBSIM_TEST_TABLES "/tasks_closed_loop.csv")),
    [](const ::testing::TestParamInfo<CsvRow>& info) { return info.param.str("name"); });

}  // namespace
}  // namespace hebbsim::testing
