// hebbsim sweep: pooled tables, parallel runs, resuming after a kill.
#include <gtest/gtest.h>

#include <filesystem>

#include "report/csv.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace hebbsim::test;

TEST(Sweep, PoolsSeedsAndResumesWithoutRedoingFinishedRuns) {
  const std::string out = ::testing::TempDir() + "/sweep";
  fs::remove_all(out);
  const std::string cmd = "sweep " + kTables + "/sweep/sweep.yaml --jobs 2 --quiet --out " + out +
                          " --plugin-path " + kTestPlugins;
  Result first = run_hebbsim(cmd);
  ASSERT_EQ(first.exit_code, 0) << first.output;

  const hebbsim::CsvTable results = hebbsim::CsvTable::read(out + "/results.csv");
  EXPECT_EQ(results.rows(), 9u);  // 3 conditions x 3 seeds
  int k = 0, n = 0;
  for (size_t i = 0; i < results.rows(); ++i) {
    if (results.at(i, "condition") != "trained") continue;
    k += std::stoi(results.at(i, "successes"));
    n += std::stoi(results.at(i, "attempts"));
  }
  EXPECT_EQ(n, 15);
  const std::string table = read_file(out + "/table.md");
  EXPECT_NE(table.find("| trained | training phase | " + std::to_string(k) + "/15 |"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("60.0 %"), std::string::npos) << table;

  // A killed sweep leaves a run without summary.json: only that one is redone.
  const std::string killed = out + "/runs/easier/seed51";
  const std::string kept = out + "/runs/base/seed50/attempts.csv";
  const auto kept_time = fs::last_write_time(kept);
  const std::string before = read_file(killed + "/attempts.csv");
  fs::remove(killed + "/summary.json");
  Result second = run_hebbsim(cmd);
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_TRUE(fs::exists(killed + "/summary.json"));
  EXPECT_EQ(read_file(killed + "/attempts.csv"), before);  // same seed, same result
  EXPECT_EQ(fs::last_write_time(kept), kept_time);
  EXPECT_EQ(read_file(out + "/table.md"), table);
}

TEST(Sweep, BadSweepFileIsReportedWithItsLocation) {
  const std::string dir = ::testing::TempDir() + "/badsweep";
  fs::create_directories(dir);
  std::ofstream(dir + "/s.yaml") << "sweep: x\nstudies:\n  a:\n    experimnt: y.yaml\n";
  Result r = run_hebbsim("sweep " + dir + "/s.yaml --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(dir + "/s.yaml:4:5: error: unknown key 'experimnt'"), std::string::npos)
      << r.output;
}
