// The test kit runs plugins as `hebbsim run` does (tests/tables/kit_as_run.csv): the same
// experiment, loaded once, run by the kit in this process and by the executable, gives the
// same attempts. What a plugin does in its tests is what it does in a run.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <hebbsim/testing.hpp>
#include <sstream>

#include "experiment.hpp"
#include "report/csv.hpp"
#include "sim_world.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace hebbsim;
using namespace hebbsim::test;

namespace {

std::vector<std::string> overrides_of(const CsvRow& row) {
  std::istringstream in(row.text("set"));
  std::vector<std::string> out;
  for (std::string s; in >> s;) out.push_back(s);
  return out;
}

// As attempts.csv writes numbers; "" for a time that never came.
std::string number(double v, bool never_below_zero = false) {
  if (never_below_zero && v < 0) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

// The experiment through the kit: its plugins, parameters, rates and phases as loaded.
std::vector<hebbsim::testing::TestRun::Attempt> run_with_kit(const ExperimentSpec& spec,
                                                             const std::string& out) {
  std::unique_ptr<SimWorld> world = spec.scene.empty() ? nullptr : make_world(spec.scene);
  hebbsim::testing::TestRun run(world.get(), {spec.seed, spec.physics_hz, spec.control_hz, out});
  for (const PluginInstance& p : spec.plugins)
    run.add(p.name, p.type.kind, p.type.create(), p.params, p.rate_hz, p.type.name);
  run.set_phases(spec.phases);
  run.start();
  return run.run_all();
}

class KitAsRun : public ::testing::TestWithParam<CsvRow> {};

TEST_P(KitAsRun, GivesTheAttemptsOfARun) {
  const CsvRow& row = GetParam();
  const std::string experiment = std::string(HEBBSIM_TEST_TABLES) + "/../" + row.str("experiment");
  const std::string dir = ::testing::TempDir() + "/kit_as_run_" + row.str("name");
  fs::remove_all(dir);
  fs::create_directories(dir + "/kit");
  std::string args =
      "run " + experiment + " --quiet --out " + dir + "/run --plugin-path " + kTestPlugins;
  LoadOptions load;
  load.plugin_paths = {kTestPlugins};
  for (const std::string& s : overrides_of(row)) {
    args += " --set " + s;
    load.overrides.push_back(s);
  }
  const Result r = run_hebbsim(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<hebbsim::testing::TestRun::Attempt> kit =
      run_with_kit(load_experiment_spec(experiment, load), dir + "/kit");

  const CsvTable logged = CsvTable::read(dir + "/run/attempts.csv");
  ASSERT_EQ(logged.rows(), kit.size());
  for (size_t i = 0; i < kit.size(); ++i) {
    SCOPED_TRACE("attempt " + std::to_string(i));
    const hebbsim::testing::TestRun::Attempt& a = kit[i];
    EXPECT_EQ(logged.at(i, "success"), a.success ? "1" : "0");
    EXPECT_EQ(logged.at(i, "reason"), a.reason);
    EXPECT_EQ(logged.at(i, "duration_s"), number(a.duration_s));
    EXPECT_EQ(logged.at(i, "robot_from_s"), number(a.robot_from_s, true));
    EXPECT_EQ(logged.at(i, "stopped_at_s"), number(a.stopped_at_s, true));
    for (const auto& [column, value] : a.annotations)
      if (logged.has(column))
        EXPECT_EQ(logged.at(i, column), value) << column;
      else  // a column the first attempt did not have
        EXPECT_NE(logged.at(i, "extra").find(column + "=" + value), std::string::npos) << column;
  }
  // The networks' files too: the same weights learnt.
  for (const auto& e : fs::directory_iterator(dir + "/kit"))
    EXPECT_EQ(read_file(e.path().string()), read_file(dir + "/run/" + e.path().filename().string()))
        << e.path().filename();
}

INSTANTIATE_TEST_SUITE_P(Rows, KitAsRun,
                         ::testing::ValuesIn(read_table(kTables + "/kit_as_run.csv")),
                         [](const ::testing::TestParamInfo<CsvRow>& info) {
                           return info.param.str("name");
                         });

}  // namespace
