// The built-in benchmarks behind `hebbsim bench`: each returns named figures
// (the keys of `hebbsim bench --json`).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace hebbsim {

using Figures = std::map<std::string, double>;

struct Benchmark {
  std::string name;  // `hebbsim bench NAME`
  std::string doc;
  std::function<Figures()> run;
};

// One line per benchmark, in bench.cpp; each lives in its own file beside it.
std::vector<Benchmark> builtin_benchmarks();

// Seconds of wall-clock time since an arbitrary start (steady clock).
double seconds_now();
// CPU seconds of the calling thread: the one-core figure, whatever else the machine does.
double thread_cpu_seconds();
// A file of the hebbsim tree (e.g. "scenes/icub_table.yaml"): under $HEBBSIM_DATA_DIR, the
// source tree this was built from, or the installed share/hebbsim, the first that has it.
std::string data_file(const std::string& relative);

}  // namespace hebbsim
