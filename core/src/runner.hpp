// The scheduler: runs an experiment's phases and attempts tick by tick.
//
// One tick is one physics step (1 / physics_hz). Inside a tick the phases run in a fixed
// order: actuate, physics, sense, task, teacher, network, arbitrate. A plugin steps on the
// ticks that are multiples of its period; each phase reads the bus as committed by the
// phase before. Physics is advanced lazily (several ticks in one call) up to the moment a
// plugin looks at the world, which gives the same result as stepping every tick.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "experiment.hpp"
#include "sim_world.hpp"

namespace hebbsim {

struct PhaseResult {
  std::string name;
  int attempts = 0;
  int successes = 0;
};

// What the run looks like at one control tick (for videos and live displays).
struct TickView {
  const AttemptInfo& attempt;
  const Bus& bus;
  SimWorld* world;  // null without a scene
};

struct AttemptResult {
  const AttemptInfo& attempt;
  bool success;
  std::string reason;
  double duration_s;
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_control_tick(const TickView&) {}
  virtual void on_attempt_end(const AttemptResult&, SimWorld*) {}
};

struct RunOptions {
  std::string out_dir;
  bool progress = true;  // one line per attempt on stderr
  std::vector<RunObserver*> observers;
};

struct RunResult {
  std::vector<PhaseResult> phases;
  double simulated_s = 0;
  double wall_s = 0;
};

// One experiment, set up: the world built, every plugin created, configured and started.
// Setting up is what `hebbsim validate` does, so plugins' own checks run there too.
class Session {
 public:
  Session(const ExperimentSpec& spec, RunOptions options);
  ~Session();
  // Runs every phase, writing attempts.csv, trajectories.csv, summary.json and the
  // plugins' own files into options.out_dir (which must exist).
  RunResult run();
  SimWorld* world();
  // Set the world up as attempt `number` of the first phase begins (every plugin's
  // begin_attempt for attempts 0..number, nothing stepped): what `hebbsim render` draws.
  void preview(int number);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

inline RunResult run_experiment(const ExperimentSpec& spec, const RunOptions& options) {
  return Session(spec, options).run();
}

// The seed of one plugin's stream: the master seed mixed with the instance name.
std::uint64_t plugin_seed(std::uint64_t master, const std::string& instance);

// Write a file so that it is either complete or absent (write to a temporary, rename).
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace hebbsim
