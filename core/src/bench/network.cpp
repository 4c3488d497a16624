#include "bench/network.hpp"

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <hebbsim/config.hpp>
#include <hebbsim/signals.hpp>
#include <random>

#include "bench/bench.hpp"
#include "plugin_loader.hpp"

namespace hebbsim {

Signal coded_signal(const std::string& prefix, int count, double min, double max, int neurons,
                    const std::string& unit) {
  Signal s;
  for (int c = 0; c < count; ++c)
    s.channels.push_back({prefix + std::to_string(c), min, max, neurons, unit});
  s.values.assign(count, 0.0);
  return s;
}

namespace {

std::string bench_dir(const NetworkBenchOptions& o) {
  static int counter = 0;  // one directory per fixture, removed by its destructor
  return (std::filesystem::temp_directory_path() /
          ("hebbsim_bench_network_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) +
           "_" + o.kernel))
      .string();
}

}  // namespace

NetworkBench::NetworkBench(const NetworkBenchOptions& o)
    : dir_(bench_dir(o)),
      run_(std::make_unique<testing::TestRun>(nullptr, testing::RunSettings{1, 20, 20, dir_})) {
  PluginType lib = PluginLoader({}, {}).find(o.plugin);
  run_->add(
      "network", lib.kind, lib.create(),
      Params(lib.parameters,
             parse_yaml_string("{kernel: " + o.kernel + ", init_sd: 0.001}", "bench"), o.plugin),
      0, o.plugin);
  run_->input("encoders", coded_signal("encoder", 8, -100, 100, 35, "deg"));
  run_->input("pixels", coded_signal("pixels", o.pixel_channels, 120, 1600, 20, "px"));
  Signal hyp = coded_signal("target", 2, 0, 1, 0, "");
  hyp.values = {1, 0};
  run_->input("task.hypotheses", hyp);
  Signal teacher = coded_signal("joint", 6, -15, 15, 45, "deg/s");
  for (int j = 3; j < 6; ++j) teacher.channels[j].neurons = 33;  // Table II: 3x45 + 3x33
  run_->input("teacher.command", teacher);
  run_->input(signals::kActor,
              {{{"actor", 0, 1, 0, ""}}, {o.learn ? signals::kTeacher : signals::kRobot}});
  PhaseSpec bench;
  bench.name = "bench";
  bench.learn = o.learn;
  bench.hypothesis = true;
  bench.time_limit_s = 1e9;  // the bench decides how long
  run_->set_phases({bench});
  run_->start();
  run_->begin();

  // A pool of smooth random inputs (a random walk), drawn before timing.
  std::mt19937_64 rng(42);
  std::normal_distribution<double> walk(0, 1);
  std::vector<double> e(8, 0), p(o.pixel_channels, 860), t(6, 0);
  for (int f = 0; f < 256; ++f) {
    for (double& v : e) v = std::clamp(v + 2 * walk(rng), -100.0, 100.0);
    for (double& v : p) v = std::clamp(v + 20 * walk(rng), 120.0, 1600.0);
    for (double& v : t) v = std::clamp(v + walk(rng), -15.0, 15.0);
    encoders_.push_back(e);
    pixels_.push_back(p);
    teacher_.push_back(t);
  }
  afferent_ = (8 * 35 + o.pixel_channels * 20) * 3 + 2 * 35;
}

NetworkBench::~NetworkBench() {
  run_.reset();
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

void NetworkBench::step() {
  const std::size_t f = frame_++ % encoders_.size();
  run_->set("encoders", encoders_[f]);
  run_->set("pixels", pixels_[f]);
  run_->set("teacher.command", teacher_[f]);
  run_->tick();
}

NetworkRate network_steps_per_s(const NetworkBenchOptions& options, double min_seconds) {
  NetworkBench bench(options);
  for (int i = 0; i < 20; ++i) bench.step();  // warm up (caches, first allocations)
  long steps = 0;
  const double wall0 = seconds_now(), cpu0 = thread_cpu_seconds();
  double wall = 0;
  do {
    for (int i = 0; i < 50; ++i) bench.step();
    steps += 50;
    wall = seconds_now() - wall0;
  } while (wall < min_seconds);
  return {steps / (thread_cpu_seconds() - cpu0), steps / wall};
}

// Steps per second of the thread's CPU time (one core, whatever else the machine runs);
// the *_wall keys give the same per wall-clock second.
Figures bench_network() {
  Figures f;
  for (const char* kernel : {"sparse", "dense"}) {
    for (const bool learn : {true, false}) {
      const NetworkRate rate = network_steps_per_s({"predictive_hebbian", kernel, learn, 54}, 1.0);
      const std::string key = std::string("network_") + (learn ? "learn" : "predict") +
                              (std::string(kernel) == "dense" ? "_dense" : "") + "_steps_per_s";
      f[key] = rate.cpu;
      f[key + "_wall"] = rate.wall;
    }
  }
  f["network_learn_speedup_vs_dense"] =
      f["network_learn_steps_per_s"] / f["network_learn_dense_steps_per_s"];
  f["network_predict_speedup_vs_dense"] =
      f["network_predict_steps_per_s"] / f["network_predict_dense_steps_per_s"];
  f["network_afferent_neurons"] = (8 * 35 + 54 * 20) * 3 + 2 * 35;
  f["network_efferent_neurons"] = 3 * 45 + 3 * 33;
  return f;
}

}  // namespace hebbsim
