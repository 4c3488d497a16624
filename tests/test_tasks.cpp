// Task plugins without physics: judgement on hand-placed cubes (tasks_judgement.csv),
// bad parameters (tasks_bad_params.csv), two-button contacts, randomisation ranges,
// balanced targets, hypotheses, determinism and parking when a phase does not run a task.
#include <gtest/gtest.h>

#include <hebbsim/goal.hpp>
#include <hebbsim/signals.hpp>
#include <hebbsim/testing.hpp>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "csv_table.hpp"
#include "kinematic_world.hpp"
#include "kit.hpp"

namespace hebbsim::testing {
namespace {

// One task plugin against a kinematic world, run as `hebbsim run` runs it (20 Hz ticks,
// seed 7) in `phases` (one test phase by default); the arbiter's control.stopped is the
// test's input. (Not named "task": its own goal, INSTANCE.goal, would be the shared task.goal.)
struct TaskUnderTest {
  KinematicWorld world;
  TestRun run{&world, {7, 20, 20}};

  TaskUnderTest(const std::string& name, const std::string& yaml,
                std::vector<PhaseSpec> phases = {phase("test")}) {
    add_plugin(run, name, "under_test", yaml);
    run.input(signals::kStopped, {{{"stopped", 0, 1, 0, ""}}, {0.0}});
    run.set_phases(std::move(phases));
    run.start();
  }
  void begin(const std::string& phase = "") {
    set_stopped(false);
    run.begin(phase);
  }
  void step(int ticks = 1) { run.tick(ticks); }
  // The arbiter's control.stopped, as the task reads it.
  void set_stopped(bool stopped) { run.set(signals::kStopped, {stopped ? 1.0 : 0.0}); }
  std::string annotation(const std::string& column) const { return run.annotation(column); }
  const std::vector<std::string>& offered() const { return run.wiring("under_test").variants; }
};

// A phase in which the task chooses among `names` only.
PhaseSpec choosing(const std::string& name, const std::vector<std::string>& names) {
  PhaseSpec p = phase(name);
  PhaseSpec::Variants v{"under_test", {}, {}};
  for (const std::string& n : names) v.names.emplace_back(n, Location{});
  if (!names.empty()) p.variants.push_back(v);
  return p;
}

// One test over all rows (each row its own trace): one process instead of one per row.
TEST(ObjectPushing, JudgesHandPlacedCubes) {
  for (const CsvRow& row : read_table(HEBBSIM_TEST_TABLES "/tasks_judgement.csv")) {
    SCOPED_TRACE(row.str("name"));
    TaskUnderTest t("object_pushing", "{choice: cycle}");
    for (int i = 0; i <= row.integer("target"); ++i) t.begin();  // cycle: 0 = left, 1 = right
    EXPECT_EQ(t.annotation("target"), row.integer("target") == 0 ? "left" : "right");
    t.world.set_object_pose(
        0, Eigen::Isometry3d(Eigen::Translation3d(row.num("x"), row.num("y"), row.num("z"))));
    t.set_stopped(row.integer("stopped") != 0);
    t.step(10);  // 0.5 s: long enough for a stopped, resting cube to count as at rest
    const std::string outcome = row.str("outcome");
    if (outcome == "none") {
      EXPECT_FALSE(t.run.ended()) << "line " << row.line() << ": ended with " << t.run.reason();
    } else {
      EXPECT_TRUE(t.run.ended()) << "line " << row.line();
      EXPECT_EQ(t.run.success(), outcome == "success")
          << "line " << row.line() << ": " << t.run.reason();
      EXPECT_NE(t.run.reason().find(row.str("reason")), std::string::npos) << t.run.reason();
      EXPECT_FALSE(t.annotation("end_x").empty());
    }
  }
}

// demo_depth: a demonstration (the teacher acts throughout) goes on after the cube entered its
// target until it is that deep inside; an attempt with a takeover (a test) still ends at first
// entry. Left target (-0.38, -0.28), half size 35 mm: 0.6 deep is within 21 mm of its centre.
TEST(ObjectPushing, DemonstrationsGoOnToDemoDepth) {
  for (const double takeover : {-1.0, 4.0}) {
    SCOPED_TRACE(takeover);
    TaskUnderTest t("object_pushing", "{choice: cycle, demo_depth: 0.6}",
                    {phase("demo"), phase("test", 4.0)});
    t.begin(takeover >= 0 ? "test" : "demo");
    ASSERT_EQ(t.annotation("target"), "left");
    auto put = [&](double x) {
      t.world.set_object_pose(0, Eigen::Isometry3d(Eigen::Translation3d(x, -0.28, -0.03)));
      t.step(2);
    };
    put(-0.38 + 0.030);  // inside, 30 mm from the centre
    EXPECT_EQ(t.run.ended(), takeover >= 0) << t.run.reason();
    put(-0.38 + 0.010);
    EXPECT_TRUE(t.run.ended());
    EXPECT_TRUE(t.run.success()) << t.run.reason();
  }
  // Entered but never as deep: the time limit ends it, a success (judged at first entry).
  TaskUnderTest t("object_pushing", "{choice: cycle, demo_depth: 0.6}",
                  {phase("demo", -1, false, 2)});
  t.begin();
  t.world.set_object_pose(0, Eigen::Isometry3d(Eigen::Translation3d(-0.35, -0.28, -0.03)));
  t.step(100);
  EXPECT_TRUE(t.run.ended());
  EXPECT_TRUE(t.run.success());
  EXPECT_NE(t.run.reason().find("not yet as deep"), std::string::npos) << t.run.reason();
}

TEST(Tasks, BadParametersFailAtTheKey) {
  for (const CsvRow& row : read_table(HEBBSIM_TEST_TABLES "/tasks_bad_params.csv")) {
    SCOPED_TRACE(row.str("name"));
    const std::string plugin = row.str("plugin");
    try {
      TaskUnderTest t(plugin, row.text("params"));
      ADD_FAILURE() << "line " << row.line() << ": no error";
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("under_test.yaml:" + row.str("where")), std::string::npos) << what;
      EXPECT_NE(what.find(row.text("message")), std::string::npos) << what;
    }
  }
}

TEST(Tasks, UnknownTaskNamesTheNearestOne) {
  try {
    PluginLoader({HEBBSIM_BINARY_DIR "/plugins"}, {}).find("object_pushin");
    FAIL() << "found a plugin that does not exist";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("object_pushing"), std::string::npos) << e.what();
  }
}

TEST(ObjectPushing, StartsInsideTheSquareBalancedAndDeterministic) {
  for (double d : {0.04, 0.02}) {
    TaskUnderTest a("object_pushing", "{d: " + std::to_string(d) + "}");
    TaskUnderTest b("object_pushing", "{d: " + std::to_string(d) + "}");
    std::map<std::string, int> targets;
    double min_x = 1, max_x = -1, min_y = 1, max_y = -1;
    for (int i = 0; i < 40; ++i) {
      a.begin();
      b.begin();
      const Eigen::Vector3d p = a.world.object_pose(0).translation();
      EXPECT_EQ(p, b.world.object_pose(0).translation()) << "same seed, same start";
      EXPECT_NEAR(p.z(), -0.05 + 0.02, 1e-12) << "resting on the table top";
      min_x = std::min(min_x, p.x()), max_x = std::max(max_x, p.x());
      min_y = std::min(min_y, p.y()), max_y = std::max(max_y, p.y());
      ++targets[a.annotation("target")];
      const Signal& h = a.run.bus().get(signals::kHypotheses);
      ASSERT_EQ(h.channels.size(), 2u);
      EXPECT_EQ(h.values[a.annotation("target") == "left" ? 0 : 1], 1.0);
      EXPECT_EQ(h.values[0] + h.values[1], 1.0);
    }
    EXPECT_GE(min_x, -0.33 - d / 2);
    EXPECT_LE(max_x, -0.33 + d / 2);
    EXPECT_GE(min_y, -0.20 - d / 2);
    EXPECT_LE(max_y, -0.20 + d / 2);
    EXPECT_GT(max_x - min_x, 0.8 * d) << "the whole square is used";
    EXPECT_GT(max_y - min_y, 0.8 * d);
    EXPECT_EQ(targets["left"], 20);
    EXPECT_EQ(targets["right"], 20);
  }
}

TEST(Tasks, APhaseRestrictsTheChoiceToItsVariants) {
  for (const CsvRow& row : read_table(HEBBSIM_TEST_TABLES "/tasks_variants.csv")) {
    SCOPED_TRACE("tasks_variants.csv line " + std::to_string(row.line()));
    std::istringstream allowed(row.str("allowed"));
    std::vector<std::string> names;
    for (std::string name; allowed >> name;) names.push_back(name);
    TaskUnderTest task(row.str("plugin"), row.text("params"), {choosing("test", names)});
    const std::vector<std::string>& offered = task.offered();
    std::map<std::string, int> counts;
    std::string first;
    for (int i = 0; i < row.integer("attempts"); ++i) {
      task.begin();
      const std::string chosen = task.annotation(row.str("column"));
      ++counts[chosen];
      if (i < 5) first += (first.empty() ? "" : " ") + chosen;
      const Signal& h = task.run.bus().get(signals::kHypotheses);
      ASSERT_EQ(h.channels.size(), offered.size());
      for (size_t k = 0; k < offered.size(); ++k)
        EXPECT_EQ(h.values[k], h.channels[k].name == chosen ? 1.0 : 0.0) << chosen;
    }
    std::istringstream expected(row.str("counts"));
    std::map<std::string, int> want;
    for (std::string cell; expected >> cell;) {
      const std::string name = cell.substr(0, cell.find('='));
      const std::string n = cell.substr(cell.find('=') + 1);
      want[name] = 1;
      if (n == "*") {
        EXPECT_GT(counts[name], 0) << name;
      } else {
        EXPECT_EQ(counts[name], std::stoi(n)) << name;
      }
    }
    for (const auto& [name, n] : counts) EXPECT_TRUE(want.count(name)) << name << " came up";
    if (!row.str("first").empty()) {
      EXPECT_EQ(first.substr(0, row.str("first").size()), row.str("first"));
    }
  }
}

// A phase that allows other variants than the last starts a fresh balanced block.
TEST(Tasks, ANewSetOfVariantsStartsAFreshBlock) {
  TaskUnderTest task("object_pushing",
                     "{targets: {a: [-0.40, -0.10], b: [-0.40, -0.20], c: [-0.40, -0.30], "
                     "d: [-0.25, -0.30]}}",
                     {choosing("three", {"a", "b", "c"}), choosing("four", {"a", "b", "c", "d"})});
  EXPECT_EQ(task.offered(), (std::vector<std::string>{"a", "b", "c", "d"}));
  task.begin("three");  // one of a block of three
  std::set<std::string> seen;
  for (int i = 0; i < 4; ++i) {
    task.begin("four");
    seen.insert(task.annotation("target"));
  }
  EXPECT_EQ(seen.size(), 4u) << "each of the four once in the new phase's first block";
}

TEST(ObjectPushing, TargetsAreGreenFlatVisualOnlyMarkers) {
  TaskUnderTest t("object_pushing", "{}");
  ASSERT_EQ(t.world.objects.size(), 3u);
  for (int i : {1, 2}) {
    const ObjectSpec& m = t.world.objects[i].spec;
    EXPECT_FALSE(m.collides);
    EXPECT_TRUE(m.fixed);
    EXPECT_LT(m.size.z(), 0.005);
    EXPECT_GT(m.rgba[1], 0.5f);
    EXPECT_LT(m.rgba[0], 0.1f);
  }
  EXPECT_EQ(t.world.objects[0].spec.size, Eigen::Vector3d::Constant(0.04));
  EXPECT_GT(t.world.objects[0].spec.rgba[0], 0.9f);
  const double distance =
      (t.world.objects[1].pose.translation() - t.world.objects[2].pose.translation()).norm();
  EXPECT_GT(distance, 0.06) << "targets distinct";
}

TEST(ObjectPushing, TimeLimitAndParkingWhenInactive) {
  PhaseSpec elsewhere = phase("elsewhere");
  elsewhere.tasks = {"other"};
  TaskUnderTest t("object_pushing", "{}", {phase("test", -1, false, 2), elsewhere});
  t.begin();
  t.step(39);
  EXPECT_FALSE(t.run.ended());
  t.step(1);
  EXPECT_TRUE(t.run.ended());
  EXPECT_EQ(t.run.reason(), "time limit");
  t.begin("elsewhere");
  EXPECT_GT(t.world.object_pose(0).translation().x(), 0.3) << "cube behind the robot";
  EXPECT_NEAR(t.world.object_pose(0).translation().z(), -0.58, 1e-12) << "on the floor";
  EXPECT_LT(t.world.object_pose(1).translation().z(), -5.0) << "marker out of sight";
}

TEST(CupMoving, JudgesHandPlacedCups) {
  for (const CsvRow& row : read_table(HEBBSIM_TEST_TABLES "/tasks_cup_judgement.csv")) {
    SCOPED_TRACE(row.str("name"));
    TaskUnderTest t("cup_moving", "{choice: cycle}");
    for (int i = 0; i <= row.integer("task"); ++i) t.begin();
    const char* tasks[] = {"near_to_near", "near_to_far", "far_to_near", "far_to_far"};
    ASSERT_EQ(t.annotation("cup_task"), tasks[row.integer("task")]);
    Eigen::Isometry3d pose(Eigen::Translation3d(row.num("x"), row.num("y"), row.num("z")));
    pose.rotate(Eigen::AngleAxisd(row.num("tilt") * M_PI / 180, Eigen::Vector3d::UnitX()));
    t.world.set_object_pose(0, pose);
    t.set_stopped(row.integer("stopped") != 0);
    t.step(10);  // 0.5 s: long enough for a stopped, resting cup to count as at rest
    const std::string outcome = row.str("outcome");
    if (outcome == "none") {
      EXPECT_FALSE(t.run.ended()) << "line " << row.line() << ": ended with " << t.run.reason();
    } else {
      EXPECT_TRUE(t.run.ended()) << "line " << row.line();
      EXPECT_EQ(t.run.success(), outcome == "success")
          << "line " << row.line() << ": " << t.run.reason();
      EXPECT_NE(t.run.reason().find(row.str("reason")), std::string::npos) << t.run.reason();
      EXPECT_FALSE(t.annotation("end_x").empty());
    }
  }
}

// Cup following, judged without physics: the palm stands still at the kinematic world's
// rest posture; the test carries the cup (as the carry actuator would) from 5 cm beside the
// palm along y at 2 cm/s, 2 cm (the palm stays beside it: followed) or 10 cm (it is left
// behind).
TEST(CupMoving, JudgesFollowingByTheGapWhileCarriedAndAtTheEnd) {
  const Eigen::Vector3d palm = KinematicWorld().hand_pose().translation();
  for (const double path : {0.02, 0.10}) {
    SCOPED_TRACE("path " + std::to_string(path));
    auto xy = [](double x, double y) {
      return "[" + std::to_string(x) + ", " + std::to_string(y) + "]";
    };
    TaskUnderTest t("cup_moving",
                    "{judge: follow, d: 0, target_size: [0.01, 0.01], starts: {s: " +
                        xy(palm.x(), palm.y() - 0.05) +
                        "}, targets: {t: " + xy(palm.x(), palm.y() - 0.05 - path) + "}}",
                    {phase("test", 1, false, 8)});
    t.begin();
    Eigen::Isometry3d cup = t.world.object_pose(0);
    const double z = cup.translation().z();
    for (int tick = 0; tick < 200 && !t.run.ended(); ++tick) {
      const double carried = std::clamp(0.02 * (t.run.attempt_info().time_s - 1), 0.0, path);
      cup.translation() = Eigen::Vector3d(palm.x(), palm.y() - 0.05 - carried, z);
      t.world.set_object_pose(0, cup);
      t.step();
      const std::vector<double>& goal = t.run.bus().get(signals::kGoal).values;
      ASSERT_NEAR(goal[Goal::kObjectY], cup.translation().y(), 1e-12) << "the goal sees the cup";
    }
    ASSERT_TRUE(t.run.ended());
    EXPECT_NEAR(t.run.attempt_info().time_s, 8, 1e-9) << "judged at the time limit";
    EXPECT_EQ(t.run.success(), path < 0.05) << t.run.reason();
    EXPECT_NEAR(std::stod(t.annotation("follow_gap_end_m")), 0.02 + path, 1e-3);
    EXPECT_NEAR(std::stod(t.annotation("follow_cup_moved_m")), path, 1e-3);
    EXPECT_NEAR(std::stod(t.annotation("follow_palm_moved_m")), 0, 1e-9);
    EXPECT_EQ(t.annotation("follow_lag_s"), "") << "a palm that never moved has no lag";
    EXPECT_GT(std::stod(t.annotation("follow_gap_carried_m")), 0.02);
  }
  // In a phase that learns, cup following is not judged: the cup tasks' judgement is.
  TaskUnderTest t("cup_moving", "{judge: follow}", {phase("train", 1, true)});
  t.begin();
  t.step(40);
  EXPECT_EQ(t.annotation("follow_gap_end_m"), "");
}

// The carry actuator (a person's hand): from the takeover on, in a phase that does not
// learn, it moves the goal's object at its speed straight to the goal's target, and holds it.
TEST(Carry, MovesTheGoalsObjectToItsTargetAtItsSpeedOnlyInTests) {
  for (const bool learn : {false, true}) {
    SCOPED_TRACE(learn ? "a phase that learns" : "a test phase");
    KinematicWorld world;
    ObjectSpec cup;
    cup.name = "cup";
    cup.shape = Shape::Cylinder;
    cup.size = {0.03, 0.03, 0.07};
    cup.pose = Eigen::Isometry3d(Eigen::Translation3d(-0.2, -0.24, -0.015));
    const int id = world.add_object(cup);
    TestRun run(&world, {1, 20, 20});
    Signal goal = Goal::signal();
    goal.values[Goal::kObject] = id;
    goal.values[Goal::kTargetX] = -0.2;
    goal.values[Goal::kTargetY] = -0.08;
    goal.values[Goal::kTargetZ] = -0.015;
    run.input(signals::kGoal, goal);
    add_plugin(run, "carry", "hand", "{speed: 0.02}");
    run.set_phases({phase(learn ? "train" : "test", 2, learn)});
    run.start();
    run.begin();
    for (int tick = 0; tick <= 400; ++tick) {
      run.tick();  // the actuator steps at the tick's start: at tick * 0.05 s
      const double y = world.object_pose(id).translation().y();
      if (tick == 80) {
        EXPECT_NEAR(y, learn ? -0.24 : -0.24 + 0.02 * 2, 1e-9) << "at 4 s";
      }
    }
    const Eigen::Vector3d end = world.object_pose(id).translation();
    EXPECT_NEAR(end.x(), -0.2, 1e-9);
    EXPECT_NEAR(end.y(), learn ? -0.24 : -0.08, 1e-9) << "held at the target";
    EXPECT_NEAR(end.z(), -0.015, 1e-9);
  }
}

// Four tasks, each once per block of four, each with its own hypothesis channel; the cup
// starts near its task's start point (d = 10 mm), upright on the table; same seed, same
// attempts.
TEST(CupMoving, FourTasksBalancedWithAHypothesisEachAndDeterministic) {
  TaskUnderTest a("cup_moving", "{}"), b("cup_moving", "{}");
  const ObjectSpec& cup = a.world.objects.at(0).spec;
  EXPECT_EQ(cup.shape, Shape::Cylinder);
  EXPECT_EQ(cup.size, Eigen::Vector3d(0.03, 0.03, 0.07));
  EXPECT_GT(cup.rgba[0], 0.8f);
  EXPECT_EQ(a.world.objects.size(), 3u) << "the cup and two target markers";
  const std::vector<Channel>& channels = a.run.bus().get(signals::kHypotheses).channels;
  ASSERT_EQ(channels.size(), 4u);
  const std::vector<std::string> names = {"near_to_near", "near_to_far", "far_to_near",
                                          "far_to_far"};
  const std::map<std::string, Eigen::Vector2d> starts = {{"near", {-0.215, -0.24}},
                                                         {"far", {-0.30, -0.24}}};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(channels[i].name, names[i]);
  for (int block = 0; block < 10; ++block) {
    std::set<std::string> seen;
    for (int i = 0; i < 4; ++i) {
      a.begin();
      b.begin();
      const std::string task = a.annotation("cup_task");
      seen.insert(task);
      EXPECT_EQ(task, b.annotation("cup_task"));
      const Eigen::Vector3d p = a.world.object_pose(0).translation();
      EXPECT_EQ(p, b.world.object_pose(0).translation()) << "same seed, same start";
      EXPECT_NEAR(p.z(), -0.05 + 0.035, 1e-12) << "standing on the table";
      const Eigen::Vector2d start = starts.at(a.annotation("start"));
      EXPECT_LE((p.head<2>() - start).cwiseAbs().maxCoeff(), 0.005 + 1e-12);
      EXPECT_EQ(task, a.annotation("start") + "_to_" + a.annotation("target"));
      const std::vector<double>& h = a.run.bus().get(signals::kHypotheses).values;
      for (int k = 0; k < 4; ++k) EXPECT_EQ(h[k], names[k] == task ? 1.0 : 0.0) << task;
      const std::vector<double>& goal = a.run.bus().get(signals::kGoal).values;
      EXPECT_EQ(goal[Goal::kAction], Goal::kPush);
      EXPECT_EQ(goal[Goal::kObjectSize], 0.06);
      EXPECT_NEAR(goal[Goal::kTargetY], -0.08, 1e-12);
    }
    EXPECT_EQ(seen.size(), 4u) << "block " << block;
  }
}

TEST(CupMoving, TimeLimitAndParkingWhenInactive) {
  PhaseSpec elsewhere = phase("elsewhere");
  elsewhere.tasks = {"other"};
  TaskUnderTest t("cup_moving", "{}", {phase("test", -1, false, 2), elsewhere});
  t.begin();
  t.step(39);
  EXPECT_FALSE(t.run.ended());
  t.step(1);
  EXPECT_TRUE(t.run.ended());
  EXPECT_EQ(t.run.reason(), "time limit");
  t.begin("elsewhere");
  EXPECT_GT(t.world.object_pose(0).translation().x(), 0.3) << "cup behind the robot";
  EXPECT_NEAR(t.world.object_pose(0).translation().z(), -0.56, 1e-12) << "on the floor";
  EXPECT_LT(t.world.object_pose(1).translation().z(), -5.0) << "marker out of sight";
}

TEST(TwoButton, GreenPressedByPalmSucceedsRedFails) {
  TaskUnderTest t("two_button", "{choice: cycle}");
  t.begin();  // green at left
  const int green = 0, red = 1;
  EXPECT_NEAR(t.world.object_pose(green).translation().y(), -0.25, 1e-12);
  EXPECT_NEAR(t.world.object_pose(red).translation().y(), -0.09, 1e-12);
  t.world.extra_contacts = {{green, "finger", 1.0}};
  t.step();
  EXPECT_FALSE(t.run.ended()) << "a finger is not a press";
  t.world.extra_contacts = {{green, "palm", 1.0}};
  t.step();
  ASSERT_TRUE(t.run.ended());
  EXPECT_TRUE(t.run.success());

  t.begin();  // green at right
  EXPECT_NEAR(t.world.object_pose(green).translation().y(), -0.09, 1e-12);
  t.world.extra_contacts = {{red, "forearm", 1.0}};
  t.step();
  ASSERT_TRUE(t.run.ended());
  EXPECT_FALSE(t.run.success());
  EXPECT_NE(t.run.reason().find("red"), std::string::npos);
  EXPECT_EQ(t.run.bus().get(signals::kHypotheses).values, (std::vector<double>{0, 1}));
}

TEST(RandomSphere, InTheSquareOnTheFloorVisualOnly) {
  TaskUnderTest t("random_sphere", "{}");
  ASSERT_EQ(t.world.objects.size(), 1u);
  EXPECT_FALSE(t.world.objects[0].spec.collides);
  std::set<double> xs;
  for (int i = 0; i < 50; ++i) {
    t.begin();
    const Eigen::Vector3d p = t.world.object_pose(0).translation();
    EXPECT_LE(std::abs(p.x() + 1.30), 0.2);
    EXPECT_LE(std::abs(p.y() + 0.15), 0.2);
    EXPECT_NEAR(p.z(), -0.60 + 0.06, 1e-12);
    xs.insert(p.x());
    t.step(5);
    EXPECT_FALSE(t.run.ended()) << "a distractor never ends an attempt";
  }
  EXPECT_EQ(xs.size(), 50u);
}

}  // namespace
}  // namespace hebbsim::testing
