// The network benchmark's fixture (shared by `hebbsim bench network` and
// bench/bench_network.cpp): a network plugin at the paper's size (8 encoders x 35,
// N pixel counters x 20, 3 delays, 2 hypotheses x 35; 6 joints, 234 efferent neurons)
// stepped on pre-drawn pseudo-random inputs, by the test kit's scheduler (one tick a step).
#pragma once

#include <hebbsim/testing.hpp>
#include <memory>
#include <string>
#include <vector>

namespace hebbsim {

// A signal of `count` channels named prefix0, prefix1, ... with one range and population
// size, all values 0: the synthetic sensors of the network's benchmark and tests.
Signal coded_signal(const std::string& prefix, int count, double min, double max, int neurons,
                    const std::string& unit);

struct NetworkBenchOptions {
  std::string plugin = "predictive_hebbian";
  std::string kernel = "sparse";  // or "dense" (the reference implementation)
  bool learn = true;              // learning step (teacher acts) or prediction step (robot)
  int pixel_channels = 54;        // 54 in the paper; more to scale the network up
};

class NetworkBench {
 public:
  explicit NetworkBench(const NetworkBenchOptions& options);
  ~NetworkBench();
  void step();  // one network step on the next input frame
  int afferent_neurons() const { return afferent_; }

 private:
  std::string dir_;
  std::unique_ptr<testing::TestRun> run_;  // the network alone, the inputs the bench's
  std::vector<std::vector<double>> encoders_, pixels_, teacher_;
  std::size_t frame_ = 0;
  int afferent_ = 0;
};

struct NetworkRate {
  double cpu;   // steps per second of this thread's CPU time (one core)
  double wall;  // steps per wall-clock second
};
// Steps per second of `options`, run for at least `min_seconds` of wall clock.
NetworkRate network_steps_per_s(const NetworkBenchOptions& options, double min_seconds);

}  // namespace hebbsim
