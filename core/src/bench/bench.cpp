#include "bench/bench.hpp"

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <stdexcept>

namespace hebbsim {

// Each benchmark lives in its own file in this folder.
Figures bench_config();
Figures bench_physics();
Figures bench_network();
Figures bench_render();
Figures bench_closed_loop();
Figures bench_teach();
Figures bench_python();

std::vector<Benchmark> builtin_benchmarks() {
  return {
      {"config", "load and merge a two-file experiment with an override (loads/s)", bench_config},
      {"physics", "simulated s per CPU s: 10 s of the arm pushing the cube, 20 Hz control",
       bench_physics},
      {"network", "predictive Hebbian network at the paper's size: steps/s, sparse vs dense",
       bench_network},
      {"render", "render the left eye (320x240) and count its pixels (frames/s, one core)",
       bench_render},
      {"closed-loop", "condition 1 shortened to 10 attempts: simulated s per CPU s, everything on",
       bench_closed_loop},
      {"teach", "hebbsim teach's live loop (window, both networks learning): control-tick ms",
       bench_teach},
      {"python",
       "hebbsim.Env.step at 20 Hz (condition 1's test, teacher's command back): "
       "steps/s, and the binding's overhead over the same loop in C++",
       bench_python},
  };
}

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string data_file(const std::string& relative) {
  std::vector<std::string> roots;
  if (const char* env = std::getenv("HEBBSIM_DATA_DIR")) roots.push_back(env);
  roots.push_back(HEBBSIM_SOURCE_DIR);
  roots.push_back(HEBBSIM_INSTALL_DATA_DIR);
  for (const auto& root : roots) {
    const std::filesystem::path p = std::filesystem::path(root) / relative;
    if (std::filesystem::exists(p)) return p.string();
  }
  throw std::runtime_error("cannot find " + relative +
                           " under $HEBBSIM_DATA_DIR, " HEBBSIM_SOURCE_DIR
                           " or " HEBBSIM_INSTALL_DATA_DIR);
}

double seconds_now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace hebbsim
