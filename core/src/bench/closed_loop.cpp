#include <filesystem>

#include "bench/bench.hpp"
#include "experiment.hpp"
#include "runner.hpp"

namespace hebbsim {

// Condition 1 as it runs in the sweep (physics, gaze, rendering and counting, teacher,
// both networks), shortened to 6 training and 4 test attempts: simulated seconds per CPU
// second of this thread, and per wall-clock second.
Figures bench_closed_loop() {
  const std::string out =
      (std::filesystem::temp_directory_path() / "hebbsim_bench_closed_loop").string();
  std::filesystem::create_directories(out);
  LoadOptions load;
  load.overrides = {"phases.train.attempts=6", "phases.test.attempts=4"};
  const ExperimentSpec spec = load_experiment_spec(data_file("configs/condition1.yaml"), load);
  RunOptions options;
  options.out_dir = out;
  options.progress = false;
  const double cpu0 = thread_cpu_seconds(), wall0 = seconds_now();
  const RunResult r = run_experiment(spec, options);
  const double cpu = thread_cpu_seconds() - cpu0, wall = seconds_now() - wall0;
  return {{"closed_loop_rtf", r.simulated_s / cpu},
          {"closed_loop_rtf_wall", r.simulated_s / wall},
          {"closed_loop_simulated_s", r.simulated_s}};
}

}  // namespace hebbsim
