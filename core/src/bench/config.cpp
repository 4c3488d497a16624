#include <filesystem>
#include <hebbsim/files.hpp>

#include "bench/bench.hpp"
#include "experiment.hpp"

namespace hebbsim {

// Loading an experiment (YAML, extends, plugin discovery, parameter checks) is on the
// start-up path of every run of a sweep.
Figures bench_config() {
  const std::string dir = std::filesystem::temp_directory_path() / "hebbsim_bench_config";
  std::filesystem::create_directories(dir);
  write_file_atomically(
      dir + "/base.yaml",
      "experiment: bench\nseed: 3\nphases: {train: {attempts: 2, learn: true}}\n");
  write_file_atomically(dir + "/child.yaml",
                        "extends: base.yaml\nphases: {train: {attempts: 3}}\n");
  const int n = 2000;
  const double t0 = seconds_now();
  for (int i = 0; i < n; ++i) load_experiment(dir + "/child.yaml", {"phases.train.learn=false"});
  const double per_load = (seconds_now() - t0) / n;
  return {{"config_loads_per_s", 1.0 / per_load}};
}

}  // namespace hebbsim
