// Every bad experiment in tests/tables/bad_experiments.csv gives exit 2 and
// FILE:LINE:COL: error: <fragment> from `hebbsim validate` and `hebbsim run`.
#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.hpp"

using namespace hebbsim::test;

class BadExperiment : public ::testing::TestWithParam<size_t> {};

TEST_P(BadExperiment, ReportsWhereAndWhat) {
  static const std::vector<CsvRow> table = read_table(kTables + "/bad_experiments.csv");
  const CsvRow& row = table.at(GetParam());
  const std::string dir = kTables + "/experiments/";
  const std::string file = dir + row.str("file");
  const std::string where =
      dir + row.str("error_file") + ":" + row.str("line") + ":" + row.str("column") + ": error: ";
  for (const std::string& verb :
       {std::string("validate"), "run --out " + ::testing::TempDir() + "/bad_run"}) {
    Result r = run_hebbsim(verb + " " + file + " --plugin-path " + kTestPlugins);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(where), std::string::npos) << "expected '" << where << "' in:\n"
                                                       << r.output;
    EXPECT_NE(r.output.find(row.text("fragment")), std::string::npos)
        << "expected '" << row.text("fragment") << "' in:\n"
        << r.output;
  }
  // Bad input writes nothing.
  EXPECT_FALSE(
      std::filesystem::exists(std::string(::testing::TempDir()) + "/bad_run/config.resolved.yaml"));
}

INSTANTIATE_TEST_SUITE_P(
    Table, BadExperiment,
    ::testing::Range<size_t>(0, read_table(kTables + "/bad_experiments.csv").size()),
    [](const ::testing::TestParamInfo<size_t>& info) {
      return test_name(read_table(kTables + "/bad_experiments.csv").at(info.param), "file");
    });

TEST(Validate, AcceptsAGoodExperiment) {
  Result r =
      run_hebbsim("validate " + kTables + "/experiments/good.yaml --plugin-path " + kTestPlugins);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("valid"), std::string::npos);
}

TEST(Validate, UnknownPluginListsEveryPathSearched) {
  Result r = run_hebbsim("validate " + kTables + "/experiments/unknown_plugin.yaml --plugin-path " +
                         kTestPlugins);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("searched:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(kTestPlugins + ": misbehaving, null_create, test_task"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("refused: plugin library '" + kTestPlugins + "/libhebbsim_bad_abi.so'"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(std::string(HEBBSIM_BINARY_DIR) + "/plugins"), std::string::npos)
      << r.output;
}

// A plugin that breaks the rules is stopped with a message naming it and what it did
// (tests/tables/plugin_faults.csv), never a crash.
TEST(PluginFaults, AreReportedNamingThePlugin) {
  for (const CsvRow& row : read_table(kTables + "/plugin_faults.csv")) {
    SCOPED_TRACE(row.str("fault"));
    Result r = run_hebbsim("run " + kTables + "/experiments/misbehaving.yaml --quiet --out " +
                           ::testing::TempDir() + "/faults --plugin-path " + kTestPlugins +
                           " --set plugins.task.params.fault=" + row.str("fault"));
    EXPECT_EQ(r.exit_code, row.integer("exit")) << r.output;
    EXPECT_NE(r.output.find(row.text("fragment")), std::string::npos)
        << "expected '" << row.text("fragment") << "' in:\n"
        << r.output;
  }
}
