#include "bench/bench.hpp"

#include <chrono>

namespace hebbsim {

// Each benchmark lives in its own file in this folder.
Figures bench_config();
Figures bench_physics();
Figures bench_network();
Figures bench_render();

std::vector<Benchmark> builtin_benchmarks() {
  return {
      {"config", "load and merge a two-file experiment with an override (loads/s)", bench_config},
      {"physics", "simulated s per CPU s: 10 s of the arm pushing the cube, 20 Hz control", bench_physics},
      {"network", "predictive Hebbian network at the paper's size: steps/s, sparse vs dense", bench_network},
      {"render", "render the left eye (320x240) and count its pixels (frames/s, one core)",
       bench_render},
  };
}

double seconds_now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace hebbsim
