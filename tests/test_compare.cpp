// hebbsim compare on hand-made sweeps whose counts are known (tests/tables/compare.csv): both
// rates, the difference over seeds with its t interval, the exact McNemar test over the
// paired attempts, and the sweeps it refuses.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.hpp"

using namespace hebbsim::test;
namespace fs = std::filesystem;

namespace {

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// A sweep as `hebbsim sweep` leaves it: sweep.json counting its finished runs, each run's
// attempts.csv (a training row, then the test attempts), and an unfinished run beside them.
// Its condition is condition1, or NAME when `spec` starts "as:NAME ".
void make_sweep(const fs::path& root, std::string spec) {
  if (spec == "notjson") return write(root / "sweep.json", "{\"conditions\": [");
  std::string condition = "condition1";
  if (spec.rfind("as:", 0) == 0) {
    condition = spec.substr(3, spec.find(' ') - 3);
    spec.erase(0, spec.find(' ') + 1);
  }
  nlohmann::json per_seed = nlohmann::json::array();
  int attempts = 0;
  std::istringstream runs(spec == "nocolumn" ? "1:1100" : spec);
  for (std::string run; runs >> run;) {
    const std::string seed = run.substr(0, run.find(':')), outcomes = run.substr(run.find(':') + 1);
    const bool moved = seed.back() == '~';
    const std::string name = "seed" + seed.substr(0, seed.size() - moved);
    std::string csv = spec == "nocolumn" ? "attempt,phase,start_x,start_y\n0,train,0,0\n"
                                         : "attempt,phase,success,start_x,start_y\n0,train,0,0,0\n";
    for (size_t i = 0; i < outcomes.size(); ++i)
      csv += std::to_string(i + 1) + ",test," +
             (spec == "nocolumn" ? "" : outcomes.substr(i, 1) + ",") +
             std::to_string(i + (moved ? 10 : 0)) + ",0\n";
    write(root / "runs/d40" / name / "attempts.csv", csv);
    write(root / "runs/d40" / name / "summary.json", "{}");
    per_seed.push_back({{"seed", std::stoi(seed)}, {"run", "runs/d40/" + name}});
    attempts += static_cast<int>(outcomes.size());
  }
  write(root / "runs/d40/seed3.partial/attempts.csv", "attempt,phase,success\n1,test,0\n");
  const nlohmann::json sweep{{"conditions",
                              {{{"study", "d40"},
                                {"condition", condition},
                                {"phase", "test"},
                                {"attempts", attempts},
                                {"per_seed", per_seed}}}}};
  write(root / "sweep.json", sweep.dump(2));
}

}  // namespace

class Compare : public ::testing::TestWithParam<size_t> {};

TEST_P(Compare, PrintsTheTableOrRefuses) {
  static const std::vector<CsvRow> table = read_table(kTables + "/compare.csv");
  const CsvRow& row = table.at(GetParam());
  // One directory per row: ctest runs the rows in parallel processes.
  const fs::path root = fs::path(::testing::TempDir()) / ("compare_" + std::to_string(GetParam()));
  fs::remove_all(root);
  make_sweep(root / "base", row.str("base"));
  make_sweep(root / "other", row.str("other"));
  const Result r =
      run_hebbsim("compare " + (root / "base").string() + " " + (root / "other").string() + " " +
                  row.str("conditions") + (row.integer("json") ? " --json" : ""));
  EXPECT_EQ(r.exit_code, row.integer("exit")) << r.output;
  EXPECT_NE(r.output.find(row.text("expected")), std::string::npos)
      << "expected '" << row.text("expected") << "' in:\n"
      << r.output;
  if (row.integer("json") && r.exit_code == 0) {  // what a script reads: the same numbers
    const nlohmann::json j = nlohmann::json::parse(r.output);
    const nlohmann::json& c = j.at("conditions").at(0);
    EXPECT_EQ(c.at("base_successes"), 4);
    EXPECT_EQ(c.at("other_successes"), 7);
    EXPECT_EQ(c.at("attempts"), 8);
    EXPECT_NEAR(c.at("difference").get<double>(), 0.375, 1e-12);
    EXPECT_NEAR(c.at("difference95").at(0).get<double>(), -1.2133, 1e-4);
    EXPECT_NEAR(c.at("difference95").at(1).get<double>(), 1.9633, 1e-4);
  }
}

INSTANTIATE_TEST_SUITE_P(Table, Compare,
                         ::testing::Range<size_t>(0, read_table(kTables + "/compare.csv").size()),
                         [](const ::testing::TestParamInfo<size_t>& info) {
                           return read_table(kTables + "/compare.csv").at(info.param).str("name");
                         });
