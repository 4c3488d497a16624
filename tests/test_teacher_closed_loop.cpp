// Each teacher alone succeeds at every task (tests/tables/tasks_closed_loop.csv),
// closed loop through the kinematic world or the Simbody world (column `world`).
// HEBBSIM_ATTEMPTS=200 runs the full count; HEBBSIM_TRACE=1 prints every tick.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <map>

#include "closed_loop.hpp"
#include "csv_table.hpp"
#include "kinematic_world.hpp"
#include "sim_world.hpp"

namespace hebbsim::testing {
namespace {

struct Figures {
  int successes = 0, attempts = 0;
  double duration = 0, first_motion = 0;
  int moved = 0;
  std::map<std::string, int> reasons, targets, target_successes;
};

Figures run_row(const CsvRow& row, int attempts) {
  std::unique_ptr<KinematicWorld> kinematic;
  std::unique_ptr<SimWorld> simbody;
  World* world;
  if (row.str("world") == "simbody") {
    simbody = make_world(HEBBSIM_SOURCE_DIR "/scenes/icub_table.yaml");
    world = simbody.get();
  } else {
    kinematic = std::make_unique<KinematicWorld>();
    world = kinematic.get();
  }
  Loop loop(*world, static_cast<std::uint64_t>(row.integer("seed")));
  loop.add(row.str("task"), "task", row.text("params"));
  if (row.integer("sphere")) loop.add("random_sphere", "sphere", "{}");
  loop.add(row.str("teacher"), "teacher", row.text("teacher_params"));
  if (simbody) simbody->build();
  loop.start();
  // The cube or the cup is object 0.
  const int watch = row.str("task") == "object_pushing" || row.str("task") == "cup_moving" ? 0 : -1;
  if (std::getenv("HEBBSIM_TRACE")) {  // one line per tick: time, phase, palm, cube, command
    loop.on_tick = [&] {
      const AttemptInfo& a = loop.attempt_info();
      const Eigen::Vector3d h = world->hand_pose().translation();
      const Eigen::Vector3d c = world->object_pose(0).translation();
      std::cout << a.number << " " << a.time_s << " phase "
                << loop.bus().get("teacher.phase").values[0] << " palm " << h.transpose()
                << " obj0 " << c.transpose() << " cmd";
      for (double v : loop.bus().get(signals::kTeacherCommand).values) std::cout << " " << v;
      std::cout << "\n";
    };
  }
  auto reset = [&] { simbody ? simbody->reset() : kinematic->reset(); };
  auto physics = [&](double dt) { simbody ? simbody->step(dt) : kinematic->step(dt); };
  Figures f;
  for (int i = 0; i < attempts; ++i) {
    AttemptOutcome out = loop.attempt(
        reset, physics, [&] { apply_arm_command(*world, loop.bus()); }, 30.0, watch);
    ++f.attempts;
    f.successes += out.success;
    f.duration += out.duration_s;
    if (out.first_motion_s >= 0) {
      f.first_motion += out.first_motion_s;
      ++f.moved;
    }
    ++f.reasons[out.reason];
    ++f.targets[out.annotations["target"]];
    f.target_successes[out.annotations["target"]] += out.success;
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
