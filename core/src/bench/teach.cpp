// `hebbsim bench teach`: does the live loop of `hebbsim teach` hold real time? Condition 1
// with the manual teacher on a scripted input trace (forward, to the right, control handed
// to the robot and back), both networks learning, a frame drawn into the window (headless:
// SDL's offscreen driver unless a display is set) at every control tick, run as fast as it
// goes: the compute time of each control tick, whose budget is 50 ms at 20 Hz.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <hebbsim/files.hpp>

#include "bench/bench.hpp"
#include "experiment.hpp"
#include "runner.hpp"
#include "teach/live_window.hpp"
#include "teach/person.hpp"

namespace hebbsim {

namespace {

// Two attempts of input: 2 s forward, 1 s to the right, the share-control button at 3.5 s
// and at 5 s (the robot acts in between), then still.
void write_trace(const std::string& path) {
  std::string trace = "attempt,t,vx,vy,vz,wx,wy,wz,buttons\n";
  for (int attempt = 0; attempt < 2; ++attempt)
    for (int k = 1; k <= 200; ++k) {
      const double t = k * 0.05;
      const double vx = t < 2 ? -0.04 : 0, vy = t >= 2 && t < 3 ? 0.04 : 0;
      const int button = (k == 70 || k == 100) ? 1 : 0;
      char row[160];
      std::snprintf(row, sizeof row, "%d,%.17g,%.17g,%.17g,0,0,0,0,%d\n", attempt, t, vx, vy,
                    button);
      trace += row;
    }
  write_file_atomically(path, trace);
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1) + 0.5))];
}

}  // namespace

Figures bench_teach() {
  const std::string dir = (std::filesystem::temp_directory_path() / "hebbsim_bench_teach").string();
  std::filesystem::create_directories(dir);
  const std::string trace = dir + "/trace.csv";
  write_trace(trace);
  if (!std::getenv("DISPLAY")) setenv("SDL_VIDEODRIVER", "offscreen", 0);
  LoadOptions load;
  load.overrides = {"phases.train.attempts=2", "phases.train.time_limit_s=10",
                    "phases.test.attempts=0"};
  ExperimentSpec written = load_experiment_spec(data_file("configs/condition1.yaml"), load);
  Node config = written.config;
  put_a_person_in(config, written, "trace", trace);
  const ExperimentSpec spec = experiment_spec(config, load);
  LiveWindow::Options live;
  live.speed = 0;
  live.hold_s = 0;
  const std::unique_ptr<LiveWindow> window = open_live_window(live);
  RunOptions options;
  options.out_dir = dir;
  options.progress = false;
  options.observers = {window.get()};
  run_experiment(spec, options);
  const std::vector<double>& ms = window->tick_ms();
  return {{"teach_tick_ms_p50", percentile(ms, 0.5)},
          {"teach_tick_ms_p99", percentile(ms, 0.99)},
          {"teach_tick_ms_max", percentile(ms, 1.0)},
          {"teach_ticks", static_cast<double>(ms.size())}};
}

}  // namespace hebbsim
