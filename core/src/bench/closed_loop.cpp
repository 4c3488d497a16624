#include <sys/resource.h>

#include <filesystem>

#include "bench/bench.hpp"
#include "experiment.hpp"
#include "module.hpp"
#include "profile/profile.hpp"
#include "runner.hpp"

namespace hebbsim {

// Condition 1 as it runs in the sweep (physics, gaze, rendering and counting, teacher,
// both networks), shortened to 6 training and 4 test attempts: simulated seconds per CPU
// second of this thread, and per wall-clock second; then, from a second run, where that CPU
// time went in ms per simulated second (closed_loop_ms_per_sim_s_PART: the scheduler's
// parts, the world's queries and renders, each plugin instance's own computation), the
// same with no object sleeping (closed_loop_rtf_awake), and the process's peak RSS.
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
  // Loading the renderer's and the codecs' modules is start-up, not simulation: done before
  // the clock starts, as when they were linked to the runtime (docs/performance.md).
  module_symbol("libhebbsim_gl.so", "hebbsim_make_gl_renderer");
  module_symbol("libhebbsim_codecs.so", "hebbsim_codecs");
  const double cpu0 = thread_cpu_seconds(), wall0 = seconds_now();
  const RunResult r = run_experiment(spec, options);
  const double cpu = thread_cpu_seconds() - cpu0, wall = seconds_now() - wall0;
  Figures f{{"closed_loop_rtf", r.simulated_s / cpu},
            {"closed_loop_rtf_wall", r.simulated_s / wall},
            {"closed_loop_simulated_s", r.simulated_s}};

  // The same run again, timed part by part (the timing itself costs a few per cent).
  Profile profile;
  options.profile = &profile;
  const double profiled0 = thread_cpu_seconds();
  run_experiment(spec, options);
  const double profiled = thread_cpu_seconds() - profiled0;
  double parts = 0;
  for (auto [name, seconds] : profile.seconds()) {
    for (char& c : name)
      if (c == ' ') c = '_';
    f["closed_loop_ms_per_sim_s_" + name] = 1e3 * seconds / r.simulated_s;
    parts += seconds;
  }
  // Outside the parts: setting up (loading plugins, building the world) and the summaries.
  f["closed_loop_ms_per_sim_s_setup"] = 1e3 * (profiled - parts) / r.simulated_s;
  f["closed_loop_profile_overhead"] = profiled / cpu - 1;
  // And once more with every object integrated at every step (physics.sleep off, the
  // physics of before), in the same process: what sleeping objects save.
  LoadOptions awake = load;
  awake.overrides.push_back("scene=" + data_file("scenes/icub_table_awake.yaml"));
  options.profile = nullptr;
  const ExperimentSpec awake_spec =
      load_experiment_spec(data_file("configs/condition1.yaml"), awake);
  const double awake0 = thread_cpu_seconds();
  const RunResult ra = run_experiment(awake_spec, options);
  f["closed_loop_rtf_awake"] = ra.simulated_s / (thread_cpu_seconds() - awake0);
  f["closed_loop_sleep_speedup"] = f["closed_loop_rtf"] / f["closed_loop_rtf_awake"];

  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  f["closed_loop_peak_rss_mb"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
  return f;
}

}  // namespace hebbsim
