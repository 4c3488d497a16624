#include "bench/bench.hpp"

#include <chrono>

namespace hebbsim {

// Each benchmark lives in its own file in this folder.
Figures bench_config();

std::vector<Benchmark> builtin_benchmarks() {
  return {
      {"config", "load and merge a two-file experiment with an override (loads/s)", bench_config},
  };
}

double seconds_now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace hebbsim
