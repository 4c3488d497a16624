// Helpers the tests share: running the hebbsim executable, reading files. Test tables:
// csv_table.hpp; CSV files hebbsim writes: report/csv.hpp (CsvTable).
#pragma once

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "csv_table.hpp"

namespace hebbsim::test {

using hebbsim::testing::CsvRow;
using hebbsim::testing::read_table;
using hebbsim::testing::test_name;

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Run a shell command and capture what it prints (stdout and stderr).
inline Result run_shell(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Run `PREFIX hebbsim ARGS` (shell fragments; PREFIX e.g. a launcher).
inline Result run_hebbsim_with(const std::string& prefix, const std::string& args) {
  return run_shell(prefix + " " + std::string(HEBBSIM_EXE) + " " + args);
}

inline Result run_hebbsim(const std::string& args) { return run_hebbsim_with("", args); }

inline const std::string kTables = HEBBSIM_TEST_TABLES;
inline const std::string kTestPlugins = std::string(HEBBSIM_BINARY_DIR) + "/test_plugins";

}  // namespace hebbsim::test
