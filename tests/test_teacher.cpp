// The scripted teacher on its own: what it publishes (Table II layout), that it stays
// within the limits, that its seed decides everything, that it keeps commanding while the
// robot acts (the network's RMSE is computed against it), and its parameter checks.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "closed_loop.hpp"
#include "kinematic_world.hpp"

namespace hebbsim::testing {
namespace {

using Commands = std::vector<std::vector<double>>;

// One object_pushing attempt with the teacher acting (or not: `apply` false), its commands.
Commands demonstrate(std::uint64_t seed, bool apply, int attempts = 1) {
  KinematicWorld world;
  Loop loop(world, seed);
  loop.add("object_pushing", "task", "{}");
  loop.add("scripted", "teacher", "{}");
  loop.start();
  Commands commands;
  loop.on_tick = [&] { commands.push_back(loop.bus().get(signals::kTeacherCommand).values); };
  for (int i = 0; i < attempts; ++i)
    loop.attempt([&] { world.reset(); }, [&](double dt) { world.step(dt); },
                 [&] {
                   if (apply) apply_arm_command(world, loop.bus());
                 },
                 apply ? 30.0 : 6.0);
  return commands;
}

TEST(Scripted, PublishesTableTwoLayout) {
  KinematicWorld world;
  Loop loop(world, 1);
  loop.add("scripted", "teacher", "{}");
  loop.start();
  const Signal& s = loop.bus().get(signals::kTeacherCommand);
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
  Loop loop(world, 3);
  loop.add("scripted", "teacher", "{}");
  loop.start();
  int ticks = 0;
  loop.on_tick = [&] {
    for (double v : loop.bus().get(signals::kTeacherCommand).values) EXPECT_EQ(v, 0.0);
    if (++ticks == 40) loop.stop();
  };
  loop.attempt([&] { world.reset(); }, [&](double dt) { world.step(dt); }, [] {}, 10.0);
  EXPECT_EQ(ticks, 40);
}

}  // namespace
}  // namespace hebbsim::testing
