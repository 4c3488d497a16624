// The whole system on a short condition 1 (Simbody world, OSMesa eye, teacher, networks):
// it runs from the command line, every output parses, the same seed gives the same bytes,
// and the report draws from it.
#include <gtest/gtest.h>

#include <filesystem>
#include <hebbsim/npy.hpp>
#include <nlohmann/json.hpp>

#include "report/csv.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace hebbsim;
using namespace hebbsim::test;

namespace {

const std::string kShort = std::string(HEBBSIM_SOURCE_DIR) +
                           "/configs/condition1.yaml --seed 5 --quiet --set "
                           "phases.train.attempts=3 --set phases.test.attempts=2";

std::string run_short(const std::string& name, const std::string& extra = "") {
  const std::string out = ::testing::TempDir() + "/e2e_" + name;
  fs::remove_all(out);
  Result r = run_hebbsim("run " + kShort + " --out " + out + " " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out;
}

}  // namespace

TEST(EndToEnd, ShortConditionOneRunsParsesAndRepeats) {
  const std::string a =
      run_short("a", "--video " + ::testing::TempDir() + "/e2e.mp4 --video-attempts 3");
  const std::string b = run_short("b");

  auto summary = nlohmann::json::parse(read_file(a + "/summary.json"));
  ASSERT_EQ(summary["phases"].size(), 2u);
  EXPECT_EQ(summary["phases"][0]["attempts"], 3);
  EXPECT_EQ(summary["phases"][1]["attempts"], 2);

  const CsvTable attempts = CsvTable::read(a + "/attempts.csv");
  ASSERT_EQ(attempts.rows(), 5u);
  EXPECT_EQ(attempts.at(3, "robot_from_s"), "4");  // the test phase hands over at 4 s
  for (size_t i = 0; i < 5; ++i) EXPECT_FALSE(attempts.at(i, "reason").empty());

  const CsvTable traj = CsvTable::read(a + "/trajectories.csv");
  EXPECT_GT(traj.rows(), 5u * 20);  // 10 Hz over attempts of several seconds
  EXPECT_TRUE(traj.has("elbow") && traj.has("hand_x") && traj.has("pushing.cube_x"));

  const NpyMatrix w = read_npy(a + "/weights_train.npy");
  EXPECT_EQ(w.cols, 234u);  // the efferent neurons of Table II
  auto side = nlohmann::json::parse(read_file(a + "/weights_train.json"));
  EXPECT_EQ(side["rows"].size(), w.rows);

  // Same seed, same bytes: every file but the wall-clock timing.
  for (const auto& e : fs::directory_iterator(a)) {
    const std::string name = e.path().filename().string();
    if (name == "timing.json") continue;
    EXPECT_EQ(read_file(e.path().string()), read_file(b + "/" + name)) << name;
  }
  EXPECT_TRUE(fs::file_size(::testing::TempDir() + "/e2e.mp4") > 10000);

  Result report = run_hebbsim("report " + a);
  EXPECT_EQ(report.exit_code, 0) << report.output;
  EXPECT_TRUE(fs::exists(a + "/report/index.html"));
  EXPECT_TRUE(fs::exists(a + "/report/fig09_weights_delay_first.png"));
  EXPECT_TRUE(fs::exists(a + "/report/fig11_mean_weights.svg"));
  EXPECT_TRUE(fs::exists(a + "/report/starts.png"));  // where each phase's attempts started
}
