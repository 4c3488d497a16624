// What hebbsim tells about an experiment without running it: `describe` (every signal with
// its publisher, readers and channels; the world's joints, objects, cameras) and the data
// flow of `validate --graph`; `reach` (where the arm can push the cube).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "report/csv.hpp"
#include "test_support.hpp"

using namespace hebbsim::test;

namespace {

const std::string kCondition1 = std::string(HEBBSIM_SOURCE_DIR) + "/configs/condition1.yaml";

TEST(Describe, ListsEverySignalWithItsPublisherReadersAndChannels) {
  Result r = run_hebbsim("describe " + kCondition1 + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto d = nlohmann::json::parse(r.output);
  std::map<std::string, nlohmann::json> signals;
  for (const auto& s : d["signals"]) signals[s["name"]] = s;
  EXPECT_EQ(signals["encoders"]["publisher"], "encoders");
  EXPECT_EQ(signals["encoders"]["readers"], nlohmann::json::array({"network"}));
  EXPECT_EQ(signals["encoders"]["channels"].size(), 8u);
  EXPECT_EQ(signals["encoders"]["channels"][0]["neurons"], 35);
  EXPECT_EQ(signals["pixels"]["channels"].size(), 54u);
  EXPECT_EQ(signals["arm.command"]["publisher"], "arbiter");
  EXPECT_EQ(signals["task.goal"]["publisher"], "the protocol, for the active task");
  EXPECT_EQ(signals["task.goal"]["shared_by"], nlohmann::json::array({"pushing: pushing.goal"}));
  EXPECT_EQ(d["world"]["joints"].size(), 12u);
  EXPECT_EQ(d["world"]["objects"][0]["name"], "pushing.cube");
  EXPECT_EQ(d["world"]["cameras"][0]["name"], "left_eye");
  EXPECT_EQ(d["plugins"].size(), 8u);
}

TEST(Graph, DrawsPhasesPluginsAndSignals) {
  const std::string dot = ::testing::TempDir() + "/c1.dot";
  Result r = run_hebbsim("validate " + kCondition1 + " --graph " + dot);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string text = read_file(dot);
  for (const char* expected :
       {"label=\"actuate\"", "label=\"arbitrate\"",
        "\"plugin:network\" -> \"signal:network.command\"",
        "\"signal:pushing.goal\" -> \"signal:task.goal\"", "\"plugin:arm\" -> \"world:\"",
        // a signal beside its publisher, in its phase's column; the legend of the edges
        "{rank=same; \"plugin:network\"; \"signal:network.command\"", "label=\"edges\""})
    EXPECT_NE(text.find(expected), std::string::npos) << expected << " in\n" << text;
  Result bad =
      run_hebbsim("validate " + kCondition1 + " --graph " + ::testing::TempDir() + "/c1.txt");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find(".dot, .svg or .png"), std::string::npos) << bad.output;
}

// reach: each row of tests/tables/reach.csv is a cube position and push direction with
// whether the arm can make that push; every solved posture inside the joints' limits.
TEST(Reach, MapsThePushesTheArmCanMake) {
  const std::string out = ::testing::TempDir() + "/reach";
  Result r = run_hebbsim("reach " + kCondition1 + " --out " + out + " --step 0.05");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const hebbsim::CsvTable csv = hebbsim::CsvTable::read(out + "/reach.csv");
  const std::vector<std::string> first{"x",         "y",        "direction_deg",
                                       "reachable", "error_mm", "shoulder_pitch_deg"};
  ASSERT_EQ(csv.header().size(), 11u);
  ASSERT_TRUE(std::equal(first.begin(), first.end(), csv.header().begin()));
  std::map<std::string, std::string> reachable;  // "x,y,direction" -> 0 or 1
  const size_t rows = csv.rows();
  for (size_t i = 0; i < rows; ++i) {
    const std::string key =
        csv.at(i, "x") + "," + csv.at(i, "y") + "," + csv.at(i, "direction_deg");
    reachable[key] = csv.at(i, "reachable");
    if (csv.at(i, "reachable") == "1") {
      EXPECT_LT(csv.number(i, "error_mm"), 2.0) << key;
    }
    EXPECT_GE(csv.number(i, "shoulder_roll_deg"), 0.0) << "shoulder roll below its limit: " << key;
  }
  EXPECT_EQ(rows, 8u * 10 * 8);  // x: -0.50..-0.15, y: -0.40..0.05 by 0.05; 8 directions
  for (const CsvRow& row : read_table(kTables + "/reach.csv")) {
    char key[64];
    std::snprintf(key, sizeof key, "%.4f,%.4f,%s", row.num("x"), row.num("y"),
                  row.str("direction_deg").c_str());
    EXPECT_EQ(reachable[key], row.str("reachable")) << key << ": " << row.str("why");
  }
  Result bad = run_hebbsim("reach " + kCondition1 + " --out " + out + " --x -0.2 -0.2");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("--x/--y"), std::string::npos) << bad.output;
}

}  // namespace
