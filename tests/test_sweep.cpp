// hebbsim sweep: pooled tables, parallel runs, resuming after a kill.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "report/csv.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace hebbsim::test;

namespace {

std::string fmt_points(double d) {  // as the table writes a difference: "+12.5"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.1f", 100 * d);
  return buf;
}

}  // namespace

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
  // The differences asked for: to minus from, the mean of the per-seed differences; two
  // studies with no start positions are never taken as paired.
  double sum = 0;
  for (const char* seed : {"50", "51", "52"}) {
    double trained = 0, tested = 0;
    for (size_t i = 0; i < results.rows(); ++i) {
      if (results.at(i, "seed") != seed) continue;
      if (results.at(i, "condition") == "trained") trained = results.number(i, "success_rate");
      if (results.at(i, "condition") == "tested") tested = results.number(i, "success_rate");
    }
    sum += tested - trained;
  }
  const std::string row = "| trained → tested | " + fmt_points(sum / 3) + " | ";
  EXPECT_NE(table.find(row), std::string::npos) << row << "\n" << table;
  EXPECT_NE(table.find("| tested → easy_test | "), std::string::npos) << table;
  EXPECT_NE(table.find("not paired"), std::string::npos) << table;
  EXPECT_NE(table.find("95 % over seeds"), std::string::npos) << table;

  // A killed sweep leaves a run unpublished (only its .partial): only that one is redone.
  const std::string killed = out + "/runs/easier/seed51";
  const std::string kept = out + "/runs/base/seed50/attempts.csv";
  const auto kept_time = fs::last_write_time(kept);
  const std::string before = read_file(killed + "/attempts.csv");
  fs::remove_all(killed);
  Result second = run_hebbsim(cmd);
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_TRUE(fs::exists(killed + "/summary.json"));
  EXPECT_EQ(read_file(killed + "/attempts.csv"), before);  // same seed, same result
  EXPECT_EQ(fs::last_write_time(kept), kept_time);
  EXPECT_EQ(read_file(out + "/table.md"), table);
}

namespace {

std::string sweep_cmd(const std::string& file, const std::string& out) {
  return "sweep " + kTables + "/sweep/" + file + " --quiet --out " + out + " --plugin-path " +
         kTestPlugins;
}

}  // namespace

// A job array's tasks (--only INDEX, in any order) and a gather give the bytes of one sweep.
TEST(Sweep, GridRunsOneByOneAndGatheredEqualOneSweep) {
  const std::string whole = ::testing::TempDir() + "/grid_whole";
  const std::string parts = ::testing::TempDir() + "/grid_parts";
  fs::remove_all(whole), fs::remove_all(parts);
  Result r = run_hebbsim(sweep_cmd("grid.yaml", whole) + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const hebbsim::CsvTable results = hebbsim::CsvTable::read(whole + "/results.csv");
  EXPECT_EQ(results.rows(), 16u);  // 2 studies x 4 cells x 2 seeds
  EXPECT_TRUE(results.has("plugins.task.params.p_success"));
  EXPECT_TRUE(results.has("plugins.task.params.max_s"));
  EXPECT_TRUE(fs::exists(whole + "/runs/longer/p_success=0.8+max_s=1.5/seed61/summary.json"));
  const std::string table = read_file(whole + "/table.md");
  EXPECT_NE(table.find("| condition | p_success | max_s | what |"), std::string::npos);
  // A breakdown in a grid names each row's cell.
  EXPECT_NE(table.find("| condition | p_success | max_s | label | k/n |"), std::string::npos)
      << table;
  EXPECT_NE(table.find("| tested_long | 0.8 | 1.5 | hello | "), std::string::npos) << table;

  Result missing = run_hebbsim(sweep_cmd("grid.yaml", parts) + " --gather");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("not finished: base p_success=0.2+max_s=0.5 seed 60"),
            std::string::npos)
      << missing.output;
  for (int i = 15; i >= 0; --i) {
    Result one = run_hebbsim(sweep_cmd("grid.yaml", parts) + " --only " + std::to_string(i));
    ASSERT_EQ(one.exit_code, 0) << one.output;
  }
  Result gathered = run_hebbsim(sweep_cmd("grid.yaml", parts) + " --gather");
  ASSERT_EQ(gathered.exit_code, 0) << gathered.output;
  for (const char* f : {"/results.csv", "/table.md", "/sweep.json"})
    EXPECT_EQ(read_file(parts + f), read_file(whole + f)) << f;

  // The report draws success over the first two axes, with the Wilson intervals beside it.
  Result report = run_hebbsim("report " + whole);
  ASSERT_EQ(report.exit_code, 0) << report.output;
  EXPECT_TRUE(fs::exists(whole + "/report/grid_success.png"));
  EXPECT_TRUE(fs::exists(whole + "/report/breakdown_label.png"));
  const std::string html = read_file(whole + "/report/index.html");
  EXPECT_NE(html.find("Wilson 95 %"), std::string::npos);
  EXPECT_NE(html.find("p_success"), std::string::npos);
}

TEST(Sweep, ListGivesEachIndexItsRunLevelByLevel) {
  const std::string out = ::testing::TempDir() + "/chain";
  Result r = run_hebbsim(sweep_cmd("chain.yaml", out) + " --list");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream lines(r.output);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "index\tlevel\tstudy\tcell\tseed\tdir\tneeds\tdone");
  for (const CsvRow& row : read_table(kTables + "/sweep_plan.csv")) {
    ASSERT_TRUE(std::getline(lines, line)) << "table line " << row.line();
    const std::string dir =
        out + "/runs/" + row.str("study") + "/" + row.str("cell") + "/seed" + row.str("seed");
    EXPECT_EQ(line, row.str("index") + "\t" + row.str("level") + "\t" + row.str("study") + "\t" +
                        row.str("cell") + "\t" + row.str("seed") + "\t" + dir + "\t" +
                        row.str("needs") + "\tno")
        << "table line " << row.line();
  }
  EXPECT_FALSE(std::getline(lines, line)) << line;

  // A level-1 run before its level-0 run: refused, naming what it needs.
  Result early = run_hebbsim(sweep_cmd("chain.yaml", out) + " --only 5");
  EXPECT_EQ(early.exit_code, 1);
  EXPECT_NE(
      early.output.find("second p_success=0.3 seed 2 needs first p_success=0.3 seed 2 (run 1)"),
      std::string::npos)
      << early.output;
  Result beyond = run_hebbsim(sweep_cmd("chain.yaml", out) + " --only 8");
  EXPECT_EQ(beyond.exit_code, 2);
  EXPECT_NE(beyond.output.find("--only 8: the sweep has runs 0 to 7"), std::string::npos)
      << beyond.output;
}

// `by: COLUMN`: each value's successes and attempts, recounted from the runs' attempts.csv.
TEST(Sweep, BreaksAConditionDownByAColumn) {
  const std::string out = ::testing::TempDir() + "/sweep_by";
  fs::remove_all(out);
  Result r = run_hebbsim(sweep_cmd("by.yaml", out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::map<std::string, std::pair<int, int>> expected;  // steps -> (successes, attempts)
  for (const char* seed : {"seed60", "seed61"}) {
    const hebbsim::CsvTable t =
        hebbsim::CsvTable::read(out + "/runs/base/" + seed + "/attempts.csv");
    for (size_t i = 0; i < t.rows(); ++i) {
      if (t.at(i, "phase") != "test") continue;
      auto& [k, n] = expected[t.at(i, "steps")];
      k += t.at(i, "success") == "1";
      ++n;
    }
  }
  ASSERT_GT(expected.size(), 2u) << "the column should take several values";
  const std::string json = read_file(out + "/sweep.json");
  const std::string table = read_file(out + "/table.md");
  EXPECT_NE(table.find("| condition | steps | k/n | success | 95 % over seeds | per seed |"),
            std::string::npos)
      << table;
  for (const auto& [value, kn] : expected) {
    const std::string row = "| tested | " + value + " | " + std::to_string(kn.first) + "/" +
                            std::to_string(kn.second) + " | ";
    EXPECT_NE(table.find(row), std::string::npos) << row << "\n" << table;
  }
  EXPECT_NE(json.find("\"column\": \"steps\""), std::string::npos);
  EXPECT_EQ(table.find("| trained | 1"), std::string::npos) << "no breakdown without by";

  Result missing = run_hebbsim(sweep_cmd("by_missing.yaml", out + "_missing"));
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find("condition 'tested' is broken down by 'target', but"),
            std::string::npos)
      << missing.output;
  EXPECT_NE(missing.output.find("has no such column"), std::string::npos) << missing.output;
}

class BadSweep : public ::testing::TestWithParam<size_t> {};

TEST_P(BadSweep, ReportsWhereAndWhat) {
  static const std::vector<CsvRow> table = read_table(kTables + "/bad_sweeps.csv");
  const CsvRow& row = table.at(GetParam());
  const std::string file = kTables + "/sweep/bad/" + row.str("file");
  const std::string out = ::testing::TempDir() + "/bad_sweep";
  fs::remove_all(out);
  Result r = run_hebbsim("sweep " + file + " --out " + out + " --plugin-path " + kTestPlugins);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const std::string where = file + ":" + row.str("line") + ":" + row.str("column") + ": error: ";
  EXPECT_NE(r.output.find(where), std::string::npos) << "expected '" << where << "' in:\n"
                                                     << r.output;
  EXPECT_NE(r.output.find(row.text("fragment")), std::string::npos)
      << "expected '" << row.text("fragment") << "' in:\n"
      << r.output;
  EXPECT_FALSE(fs::exists(out + "/runs"));  // bad input runs nothing
}

INSTANTIATE_TEST_SUITE_P(
    Table, BadSweep, ::testing::Range<size_t>(0, read_table(kTables + "/bad_sweeps.csv").size()),
    [](const ::testing::TestParamInfo<size_t>& info) {
      return test_name(read_table(kTables + "/bad_sweeps.csv").at(info.param), "file");
    });

// demos_from: a study's learning phases replay the recorded demonstrations of another study,
// or of its own first grid cell (same seed), and its tests run live, which gives what its own
// run gives; only the run that simulated them records; a source without its recording is
// not counted.
TEST(Sweep, AStudyLearnsFromAnothersDemonstrationsAsItsOwnRunWould) {
  const std::string out = ::testing::TempDir() + "/demos", live = out + "_live";
  fs::remove_all(out);
  fs::remove_all(live);
  Result r = run_hebbsim(sweep_cmd("demos.yaml", out) + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  Result own = run_hebbsim("run " + std::string(HEBBSIM_SOURCE_DIR) +
                           "/configs/vision_only.yaml --seed 1 --quiet --set "
                           "phases.train.attempts=3 --set phases.train.time_limit_s=6 --set "
                           "phases.test.attempts=2 --set plugins.network.params.eta=0.004 --out " +
                           live);
  ASSERT_EQ(own.exit_code, 0) << own.output;
  const std::string source = out + "/runs/pushing/eta=0.002/seed1";
  const std::string replayed = out + "/runs/vision/eta=0.004/seed1";
  EXPECT_TRUE(fs::exists(source + "/demos.h5"));
  for (const char* run : {"pushing/eta=0.004", "vision/eta=0.002", "vision/eta=0.004"}) {
    EXPECT_FALSE(fs::exists(out + "/runs/" + run + "/seed1/demos.h5")) << run;
    const hebbsim::CsvTable t =
        hebbsim::CsvTable::read(out + "/runs/" + run + "/seed1/attempts.csv");
    EXPECT_EQ(t.at(0, "reason").rfind("replayed: ", 0), 0u) << run;  // learned, not simulated
  }
  EXPECT_EQ(hebbsim::CsvTable::read(source + "/attempts.csv").at(0, "reason").rfind("replayed", 0),
            std::string::npos);
  for (const char* weights : {"weights_train.npy", "weights_test.npy"})
    EXPECT_EQ(read_file(replayed + "/" + weights), read_file(live + "/" + weights)) << weights;
  const hebbsim::CsvTable a = hebbsim::CsvTable::read(replayed + "/attempts.csv");
  const hebbsim::CsvTable b = hebbsim::CsvTable::read(live + "/attempts.csv");
  ASSERT_EQ(a.rows(), b.rows());
  for (size_t i = 0; i < a.rows(); ++i) {
    EXPECT_EQ(a.at(i, "success"), b.at(i, "success")) << "row " << i;
    if (a.at(i, "phase") == "test") {
      EXPECT_EQ(a.at(i, "reason"), b.at(i, "reason")) << "row " << i;
    }
  }
  // The recording holds the 3 learning attempts only, not the tests.
  if (std::system("/usr/bin/python3 -c 'import h5py' 2>/dev/null") == 0) {
    const std::string read = "/usr/bin/python3 " + std::string(HEBBSIM_SOURCE_DIR) +
                             "/tests/read_demos.py " + source + "/demos.h5 3";
    EXPECT_EQ(std::system(read.c_str()), 0) << read;
  }

  // sweep.json names each seed's run; the report maps where the pushing task's test attempts
  // started and how they ended, from those runs (this is the tests' one sweep of real pushing).
  EXPECT_NE(read_file(out + "/sweep.json").find("\"run\": \"runs/vision/eta=0.004/seed1\""),
            std::string::npos);
  Result report = run_hebbsim("report " + out);
  ASSERT_EQ(report.exit_code, 0) << report.output;
  EXPECT_TRUE(fs::exists(out + "/report/starts.png"));
  EXPECT_EQ(read_file(out + "/report/index.html").find("start positions: not drawn"),
            std::string::npos);

  fs::remove(source + "/demos.h5");
  Result again = run_hebbsim(sweep_cmd("demos.yaml", out));
  EXPECT_EQ(again.exit_code, 2) << again.output;
  EXPECT_NE(again.output.find("demos.h5 is missing (status.json lists it"), std::string::npos)
      << again.output;
}
