// What hebbsim tells about an experiment without running it: `describe` (every signal with
// its publisher, readers and channels; the world's joints, objects, cameras) and the data
// flow of `validate --graph`.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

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

}  // namespace
