// The scripted teacher on its own: what it publishes (Table II layout), that it stays
// within the limits, that its seed decides everything, that it keeps commanding while the
// robot acts (the network's RMSE is computed against it), that its neutral approach hides
// the target until it lines up, and its parameter checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <hebbsim/device.hpp>
#include <hebbsim/goal.hpp>
#include <hebbsim/signals.hpp>
#include <string>
#include <vector>

#include "csv_table.hpp"
#include "kinematic_world.hpp"
#include "kit.hpp"

namespace hebbsim::testing {
namespace {

using Commands = std::vector<std::vector<double>>;

// Every tick of the attempt under way (the one it ends on included), `record` after each.
void run_attempt(TestRun& run, const std::function<void()>& record) {
  run.begin();
  for (bool going = true; going;) {
    going = run.tick();
    record();
  }
  run.end();
}

// The teacher with a task on the kinematic world, as a run has them at 20 Hz: with the
// arbiter (the teacher acts throughout) and the arm's actuator when `acting`.
void add_teacher(TestRun& run, const std::string& task_params, const std::string& teacher_params,
                 bool acting) {
  add_plugin(run, "object_pushing", "pushing", task_params);
  add_plugin(run, "scripted", "teacher", teacher_params);
  if (!acting) return;
  add_plugin(run, "takeover", "arbiter", "{robot: '', stop: ''}");  // no network
  add_plugin(run, "joint_velocity", "arm");
}

// One object_pushing attempt with the teacher acting (or not: `apply` false), its commands.
Commands demonstrate(std::uint64_t seed, bool apply, int attempts = 1) {
  KinematicWorld world;
  TestRun run(&world, {seed, 20, 20});
  add_teacher(run, "{}", "{}", apply);
  run.set_phases({phase("demo", -1, false, apply ? 30 : 6)});
  run.start();
  Commands commands;
  for (int i = 0; i < attempts; ++i)
    run_attempt(run, [&] { commands.push_back(run.bus().get(signals::kTeacherCommand).values); });
  return commands;
}

// One attempt towards the first target listed (choice: cycle), the cube where the seed puts
// it: the teacher's command and phase at every tick.
struct Demonstration {
  Commands commands;
  std::vector<int> phases;
};

Demonstration towards_first(const std::string& targets, const std::string& approach) {
  KinematicWorld world;
  TestRun run(&world, {21, 20, 20});
  add_teacher(run, "{choice: cycle, targets: " + targets + "}", "{approach: " + approach + "}",
              true);
  run.start();
  Demonstration d;
  run_attempt(run, [&] {
    d.commands.push_back(run.bus().get(signals::kTeacherCommand).values);
    d.phases.push_back(static_cast<int>(run.bus().get("teacher.phase").values[0]));
  });
  return d;
}

// approach: neutral heads behind the cube on the bisector of the pushes to both targets:
// until it lines up (phase 2), its commands are the same whichever target the attempt has. The
// corner approach heads for its own target's side from the first movement.
TEST(Scripted, TheNeutralApproachSaysNothingOfTheTarget) {
  const std::string left_first = "{left: [-0.38, -0.28], right: [-0.40, -0.195]}";
  const std::string right_first = "{right: [-0.40, -0.195], left: [-0.38, -0.28]}";
  for (const std::string approach : {"neutral", "corner"}) {
    SCOPED_TRACE(approach);
    const Demonstration left = towards_first(left_first, approach);
    const Demonstration right = towards_first(right_first, approach);
    std::size_t approach_ticks = 0;
    while (approach_ticks < std::min(left.phases.size(), right.phases.size()) &&
           left.phases[approach_ticks] < 2 && right.phases[approach_ticks] < 2)
      ++approach_ticks;
    const bool same = std::equal(left.commands.begin(), left.commands.begin() + approach_ticks,
                                 right.commands.begin());
    EXPECT_GT(approach_ticks, 20u) << "the approach lasts more than a second";
    EXPECT_NE(left.commands, right.commands) << "each pushes towards its own target";
    if (approach == "neutral")
      EXPECT_TRUE(same) << "the approach differs by target";
    else
      EXPECT_FALSE(same) << "the control: the corner approach shows the target";
  }
}

TEST(Scripted, PublishesTableTwoLayout) {
  KinematicWorld world;
  TestRun run(&world, {1, 20, 20});
  add_plugin(run, "scripted", "teacher");
  run.input(signals::kGoal, Goal::signal());  // no task: no goal
  run.start();
  const Signal& s = run.bus().get(signals::kTeacherCommand);
  const std::vector<std::string> names = {"shoulder_pitch", "shoulder_roll", "elbow",
                                          "wrist_prosup",   "wrist_pitch",   "wrist_yaw"};
  const std::vector<int> neurons = {45, 45, 45, 33, 33, 33};
  const std::vector<double> limit = {15, 15, 15, 15, 15, 20};
  ASSERT_EQ(s.channels.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(s.channels[i].name, names[i]);
    EXPECT_EQ(s.channels[i].neurons, neurons[i]);
    EXPECT_EQ(s.channels[i].min, -limit[i]);
    EXPECT_EQ(s.channels[i].max, limit[i]);
    EXPECT_EQ(s.channels[i].unit, "deg/s");
  }
}

TEST(Scripted, WithinLimitsMovingAndSeedDetermined) {
  const Commands a = demonstrate(11, true, 3);
  const Commands b = demonstrate(11, true, 3);
  const Commands c = demonstrate(12, true, 3);
  EXPECT_EQ(a, b) << "same seed, same demonstration";
  EXPECT_NE(a, c) << "another seed, another demonstration";
  const std::vector<double> limit = {15, 15, 15, 15, 15, 20};
  double peak = 0;
  for (const auto& cmd : a)
    for (int i = 0; i < 6; ++i) {
      EXPECT_LE(std::abs(cmd[i]), limit[i] + 1e-9);
      peak = std::max(peak, std::abs(cmd[i]));
    }
  EXPECT_GT(peak, 5.0) << "it does move the arm";
}

TEST(Scripted, KeepsCommandingWhileTheRobotActs) {
  // The robot "acts" by holding still: the teacher must keep asking for motion.
  const Commands commands = demonstrate(5, false);
  ASSERT_GT(commands.size(), 100u);
  double late = 0;
  for (size_t k = 60; k < commands.size(); ++k)
    for (double v : commands[k]) late = std::max(late, std::abs(v));
  EXPECT_GT(late, 2.0);
}

TEST(Scripted, IdleWithoutATask) {
  KinematicWorld world;
  TestRun run(&world, {3, 20, 20});
  add_plugin(run, "scripted", "teacher");
  run.input(signals::kGoal, Goal::signal());  // what the protocol publishes without a task
  run.start();
  run.begin();
  for (int tick = 0; tick < 40; ++tick) {
    ASSERT_TRUE(run.tick()) << "nothing ends an attempt without a task";
    for (double v : run.bus().get(signals::kTeacherCommand).values) EXPECT_EQ(v, 0.0);
  }
}

// The joint_drag teacher: one device axis per joint (tests/tables/joint_drag.csv), and the
// device input smoothed (the default 0.15 s): a held axis reaches its speed within 1 s,
// and letting go stills the joint.
TEST(JointDrag, TurnsOneJointPerDeviceAxis) {
  const std::vector<std::string> joints = {"shoulder_pitch", "shoulder_roll", "elbow",
                                           "wrist_prosup",   "wrist_pitch",   "wrist_yaw"};
  for (const CsvRow& row : read_table(HEBBSIM_TEST_TABLES "/joint_drag.csv")) {
    SCOPED_TRACE(row.str("name"));
    KinematicWorld world;
    TestRun run(&world, {1, 20, 20});
    const std::string axes = row.text("axes");
    add_plugin(run, "joint_drag", "teacher",
               "{smoothing_s: 0" + (axes.empty() ? "" : ", axes: " + axes) + "}");
    DeviceInput in;
    in.linear = {row.num("vx"), row.num("vy"), row.num("vz")};
    in.angular = {row.num("wx"), row.num("wy"), row.num("wz")};
    run.input(signals::kDevice, {DeviceInput::channels(), in.values()});
    run.start();
    run.begin();
    run.tick();
    const std::vector<double> command = run.bus().get(signals::kTeacherCommand).values;
    ASSERT_EQ(command.size(), joints.size());
    for (size_t j = 0; j < joints.size(); ++j)
      EXPECT_NEAR(command[j], row.num(joints[j]), 1e-9) << joints[j];
  }
}

TEST(JointDrag, SmoothsTheDeviceAndStillsWhenLetGo) {
  KinematicWorld world;
  TestRun run(&world, {1, 20, 20});
  add_plugin(run, "joint_drag", "teacher");
  DeviceInput in;
  in.linear.x() = 0.04;
  run.input(signals::kDevice, {DeviceInput::channels(), in.values()});
  run.start();
  run.begin();
  std::vector<double> pitch;
  while (pitch.size() < 40) {
    run.tick();
    pitch.push_back(run.bus().get(signals::kTeacherCommand).values[0]);
    if (pitch.size() == 20) run.set(signals::kDevice, DeviceInput().values());  // 1 s held, let go
  }
  ASSERT_EQ(pitch.size(), 40u);
  EXPECT_GT(pitch[0], 3) << "a first step towards the speed";
  EXPECT_LT(pitch[0], 10);
  EXPECT_NEAR(pitch[19], 15, 0.15) << "1 s held: at the speed";
  EXPECT_EQ(pitch[39], 0) << "1 s after letting go: still";
}

}  // namespace
}  // namespace hebbsim::testing
