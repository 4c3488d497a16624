// Hostile inputs and faults (tests/tables/hostile_inputs.csv): each row's command gives
// its exit code and message, and leaves the files it says, within a minute (a hang fails).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "test_support.hpp"

using namespace hebbsim::test;
namespace fs = std::filesystem;

namespace {

const std::vector<CsvRow>& table() {
  static const std::vector<CsvRow> rows = read_table(kTables + "/hostile_inputs.csv");
  return rows;
}

std::string expand(std::string s, const std::map<std::string, std::string>& vars) {
  for (const auto& [k, v] : vars)
    for (size_t at; (at = s.find(k)) != std::string::npos;) s.replace(at, k.size(), v);
  return s;
}

// A shell command's exit code and output (a signal is 128 + its number, as shells say).
Result shell(const std::string& cmd) {
  std::string quoted = "'";
  for (char c : cmd) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return run_shell("timeout 60 bash -c " + quoted + "'");
}

}  // namespace

class Hostile : public ::testing::TestWithParam<size_t> {};

TEST_P(Hostile, RefusedClearlyNothingLost) {
  const CsvRow& row = table().at(GetParam());
  const std::string dir = ::testing::TempDir() + "/hostile/" + row.str("class");
  fs::remove_all(dir);
  const std::map<std::string, std::string> vars = {
      {"{hebbsim}", HEBBSIM_EXE},
      {"{out}", dir + "/out"},
      {"{tmp}", dir + "/tmp"},
      {"{exp}", kTables + "/experiments"},
      {"{hostile}", kTables + "/hostile"},
      {"{plugins}", kTestPlugins},
      {"{configs}", std::string(HEBBSIM_SOURCE_DIR) + "/configs"}};
  if (!row.str("setup").empty()) {
    const Result setup = shell(expand(row.str("setup"), vars));
    ASSERT_EQ(setup.exit_code, 0) << setup.output;
  }
  const Result r = shell(expand(row.text("command"), vars));
  EXPECT_EQ(r.exit_code, row.integer("exit")) << r.output;
  EXPECT_NE(r.output.find(row.text("fragment")), std::string::npos)
      << "expected '" << row.text("fragment") << "' in:\n"
      << r.output;
  std::istringstream files(row.text("files"));
  for (std::string f; std::getline(files, f, '|');) {
    const bool present = f[0] == '+';
    const size_t tilde = f.find('~');
    const std::string path =
        dir + "/out/" + f.substr(1, tilde == std::string::npos ? tilde : tilde - 1);
    EXPECT_EQ(fs::exists(path), present) << path;
    if (present && tilde != std::string::npos) {
      EXPECT_NE(read_file(path).find(f.substr(tilde + 1)), std::string::npos)
          << path << " should hold '" << f.substr(tilde + 1) << "':\n"
          << read_file(path);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Table, Hostile, ::testing::Range<size_t>(0, table().size()),
                         [](const ::testing::TestParamInfo<size_t>& info) {
                           return table().at(info.param).str("class");
                         });
