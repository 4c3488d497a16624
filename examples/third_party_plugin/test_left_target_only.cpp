// The example task alone, without the simulator: a FakeWorld holds the cube where the test
// puts it, and the test kit runs the task as `hebbsim run` would (its scheduler, ticks and
// random streams).
#include <gtest/gtest.h>

#include <hebbsim/testing.hpp>
#include <set>
#include <string>

#include "left_target_only.hpp"

namespace {

using hebbsim::Kind;
using hebbsim::testing::FakeWorld;
using hebbsim::testing::TestRun;

// One attempt with the cube put at (x, y) on the table; the task's verdict after one tick.
struct Outcome {
  bool ended, success;
  std::string reason;
};
Outcome push_to(double x, double y, int attempt_target) {
  FakeWorld world;
  TestRun run(&world, {/*seed*/ 1, /*physics_hz*/ 20, /*control_hz*/ 20});
  // choice: cycle makes attempt n's target n % 2 (0 = left, 1 = right).
  run.add<LeftTargetOnly>("pushing", Kind::Task, "{choice: cycle}");
  run.start();
  for (int i = 0; i < attempt_target; ++i) {
    run.begin();
    run.end();
  }
  run.begin();
  const int cube = 0;  // the first object the task added
  world.set_object_pose(cube, hebbsim::tasks::translation({x, y, -0.05 + 0.02}));
  run.tick();
  return {run.ended(), run.success(), run.reason()};
}

// The default targets: left at (-0.38, -0.28), right at (-0.40, -0.195).
TEST(LeftTargetOnly, SucceedsAtTheLeftTargetWhateverTheAttemptsTarget) {
  for (int target : {0, 1}) {
    const Outcome o = push_to(-0.38, -0.28, target);
    EXPECT_TRUE(o.ended && o.success) << o.reason;
  }
}

TEST(LeftTargetOnly, FailsAtTheRightTargetEvenWhenItIsTheAttemptsTarget) {
  const Outcome o = push_to(-0.40, -0.195, 1);
  EXPECT_TRUE(o.ended);
  EXPECT_FALSE(o.success);
  EXPECT_EQ(o.reason, "cube in target right, not the left one");
}

TEST(LeftTargetOnly, UndecidedOutsideTheTargets) {
  EXPECT_FALSE(push_to(-0.33, -0.20, 0).ended);  // still in the start square
}

TEST(LeftTargetOnly, DeclaresWhatItPublishesAndShares) {
  FakeWorld world;
  TestRun run(&world);
  run.add<LeftTargetOnly>("pushing", Kind::Task);
  run.start();
  std::set<std::string> published;
  for (const auto& port : run.wiring("pushing").publishes) published.insert(port.signal);
  EXPECT_EQ(published.count("pushing.goal"), 1u);
  EXPECT_EQ(published.count("pushing.hypotheses"), 1u);
  EXPECT_TRUE(run.bus().has("task.goal")) << "shared as the active task's goal";
}

}  // namespace
