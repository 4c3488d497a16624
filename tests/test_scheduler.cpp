// The scheduler's promises: same seed, same bytes; a phase reads one snapshot of the bus;
// each plugin gets its own stream; outputs parse.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "experiment.hpp"
#include "report/csv.hpp"
#include "runner.hpp"
#include "stats.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace hebbsim;
using namespace hebbsim::test;

namespace {

std::string run_to(const std::string& experiment, const std::string& out,
                   const std::string& extra = "") {
  fs::remove_all(out);
  Result r = run_hebbsim("run " + experiment + " --quiet --out " + out + " --plugin-path " +
                         kTestPlugins + " " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out;
}

}  // namespace

TEST(Scheduler, SameSeedGivesByteIdenticalOutputs) {
  const std::string exp = kTables + "/experiments/good.yaml";
  const std::string a = run_to(exp, ::testing::TempDir() + "/det_a");
  const std::string b = run_to(exp, ::testing::TempDir() + "/det_b");
  int compared = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    const std::string name = e.path().filename().string();
    if (name == "timing.json") continue;  // wall-clock figures, documented as the one exception
    EXPECT_EQ(read_file(e.path().string()), read_file(b + "/" + name)) << name;
    ++compared;
  }
  EXPECT_GE(compared, 3);
  const std::string c = run_to(exp, ::testing::TempDir() + "/det_c", "--seed 8");
  EXPECT_NE(read_file(a + "/attempts.csv"), read_file(c + "/attempts.csv"));
}

TEST(Scheduler, SummaryCountsEveryPhase) {
  const std::string out =
      run_to(kTables + "/experiments/good.yaml", ::testing::TempDir() + "/summary");
  auto summary = nlohmann::json::parse(read_file(out + "/summary.json"));
  EXPECT_EQ(summary["experiment"], "good");
  EXPECT_EQ(summary["seed"], 7);
  ASSERT_EQ(summary["phases"].size(), 2u);
  EXPECT_EQ(summary["phases"][0]["name"], "train");
  EXPECT_EQ(summary["phases"][0]["attempts"], 5);
  const CsvTable attempts = CsvTable::read(out + "/attempts.csv");
  ASSERT_EQ(attempts.rows(), 9u);
  int successes = 0;
  for (size_t i = 0; i < 5; ++i) successes += std::stoi(attempts.at(i, "success"));
  EXPECT_EQ(summary["phases"][0]["successes"], successes);
  EXPECT_EQ(attempts.at(0, "label"), "hello");
  // Without a network the robot stops at takeover (1 s), which the log records.
  EXPECT_EQ(attempts.at(5, "robot_from_s"), "1");
  EXPECT_EQ(attempts.at(5, "stopped_at_s"), "1");
  // The resolved config loads again as an experiment.
  Node resolved = load_experiment(out + "/config.resolved.yaml");
  EXPECT_EQ(resolved.at("phases").at("test").at("takeover_s").as_double(), 1.0);
}

TEST(Scheduler, StepsAtTheDeclaredRate) {
  // test_task records its step count: at 20 Hz an attempt of d seconds has 20 d steps.
  const std::string out =
      run_to(kTables + "/experiments/good.yaml", ::testing::TempDir() + "/rate");
  const CsvTable attempts = CsvTable::read(out + "/attempts.csv");
  for (size_t i = 0; i < attempts.rows(); ++i) {
    double d = std::stod(attempts.at(i, "duration_s"));
    EXPECT_EQ(std::stoi(attempts.at(i, "steps")), static_cast<int>(std::lround(d * 20)))
        << "row " << i;
  }
}

TEST(Scheduler, PluginStreamsDependOnSeedAndName) {
  EXPECT_EQ(plugin_seed(1, "task"), plugin_seed(1, "task"));
  EXPECT_NE(plugin_seed(1, "task"), plugin_seed(2, "task"));
  EXPECT_NE(plugin_seed(1, "task"), plugin_seed(1, "teacher"));
  // Each attempt its own stream, none the run's first.
  EXPECT_NE(plugin_seed(1, "task", 0), plugin_seed(1, "task"));
  EXPECT_NE(plugin_seed(1, "task", 0), plugin_seed(1, "task", 1));
  EXPECT_EQ(plugin_seed(1, "task", 3), plugin_seed(1, "task", 3));
}

TEST(Bus, PublishedValuesAppearOnlyAfterCommit) {
  Bus bus;
  bus.publish("s", Signal{{{"a", 0, 1, 10, ""}}, {0.5}});
  EXPECT_FALSE(bus.has("s"));
  bus.commit();
  ASSERT_TRUE(bus.has("s"));
  bus.set("s", {0.7});
  EXPECT_EQ(bus.get("s").values[0], 0.5);  // the snapshot
  bus.commit();
  EXPECT_EQ(bus.get("s").values[0], 0.7);
  EXPECT_THROW(bus.set("s", {1, 2}), std::invalid_argument);
  EXPECT_THROW(bus.get("missing"), std::runtime_error);
}

TEST(Stats, WilsonIntervalMatchesKnownValues) {
  struct Row {
    int k, n;
    double lo, hi;
  };
  // Reference values: Wilson score interval, z = 1.96 (e.g. R's prop.test without correction).
  for (Row r : {Row{37, 40, 0.8014, 0.9742}, Row{0, 10, 0.0, 0.2775}, Row{10, 10, 0.7225, 1.0},
                Row{20, 40, 0.3520, 0.6480}}) {
    auto [lo, hi] = wilson_interval(r.k, r.n);
    EXPECT_NEAR(lo, r.lo, 1e-4) << r.k << "/" << r.n;
    EXPECT_NEAR(hi, r.hi, 1e-4) << r.k << "/" << r.n;
  }
}
