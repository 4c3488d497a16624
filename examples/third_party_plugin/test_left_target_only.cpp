// The example task alone, without the simulator: a FakeWorld holds the cube where the test
// puts it, a TestContext stands in for the scheduler.
#include <gtest/gtest.h>

#include <hebbsim/testing.hpp>

#include "left_target_only.hpp"

namespace {

using hebbsim::testing::FakeWorld;
using hebbsim::testing::TestContext;

// One attempt with the cube put at (x, y) on the table; the task's verdict after one step.
struct Outcome {
  bool ended, success;
  std::string reason;
};
Outcome push_to(double x, double y, int attempt_target) {
  FakeWorld world;
  TestContext ctx(&world, "pushing");
  LeftTargetOnly task;
  // choice: cycle makes attempt n's target n % 2 (0 = left, 1 = right).
  task.configure(hebbsim::testing::params_for<LeftTargetOnly>("{choice: cycle}"), ctx);
  task.start(ctx);
  ctx.commit();
  ctx.attempt_info().tasks = {"pushing"};
  for (int i = 0; i <= attempt_target; ++i) task.begin_attempt(ctx);
  const int cube = 0;  // the first object the task added
  world.set_object_pose(cube, hebbsim::tasks::translation({x, y, -0.05 + 0.02}));
  ctx.attempt_info().time_s = 0.05;
  task.step(ctx);
  return {ctx.ended(), ctx.success(), ctx.reason()};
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
  TestContext ctx(&world, "pushing");
  LeftTargetOnly task;
  task.configure(hebbsim::testing::params_for<LeftTargetOnly>("{}"), ctx);
  EXPECT_EQ(ctx.ports().publishes.count("pushing.goal"), 1u);
  EXPECT_EQ(ctx.ports().publishes.count("pushing.hypotheses"), 1u);
  task.start(ctx);
  ctx.commit();
  EXPECT_TRUE(ctx.signals().has("task.goal")) << "shared as the active task's goal";
}

}  // namespace
