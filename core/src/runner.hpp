// A run of an experiment: its phases and attempts through the scheduler
// (hebbsim/scheduler.hpp), with what a run writes (attempts.csv, trajectories.csv,
// summary.json) and who watches it (videos, the teaching window, datasets).
#pragma once

#include <atomic>
#include <functional>
#include <hebbsim/files.hpp>
#include <hebbsim/overlay.hpp>
#include <hebbsim/scheduler.hpp>
#include <optional>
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
  SimWorld* world;         // null without a scene
  const Overlay& overlay;  // what every plugin draws now
};

struct AttemptResult {
  const AttemptInfo& attempt;
  bool success;
  std::string reason;
  double duration_s;
  double robot_from_s, stopped_at_s;  // < 0: never
  const Overlay& overlay;
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // At every control tick, before the networks step: the bus as they read it (what a
  // demonstration dataset records; the view's overlay is empty).
  virtual void on_network_inputs(const TickView&) {}
  // At every control tick, after arbitration.
  virtual void on_control_tick(const TickView&) {}
  virtual void on_attempt_end(const AttemptResult&, SimWorld*) {}
};

// One recorded attempt (hebbsim replay): the bus as the networks read it, sample by sample.
struct ReplayDemo {
  int number = 0;  // the attempt number over the recorded run
  bool success = false;
  std::string reason;
  double robot_from_s = -1, stopped_at_s = -1;
  std::vector<double> times;  // seconds into the attempt, one per sample
  std::vector<std::pair<std::string, std::vector<std::vector<double>>>>
      signals;  // samples x channels
};

// Demonstrations to learn from: a learning phase with demos here is replayed, not simulated.
class ReplaySource {
 public:
  virtual ~ReplaySource() = default;
  virtual const std::vector<ReplayDemo>* demos(const std::string& phase) const = 0;
};

class Profile;

struct RunOptions {
  std::string out_dir;
  bool progress = true;  // one line per attempt on stderr
  std::vector<RunObserver*> observers;
  const ReplaySource* replay = nullptr;
  // Set by another thread or an observer: the current attempt ends (not counted) and the
  // run finishes, writing its outputs.
  const std::atomic<bool>* stop = nullptr;
  // Called once every plugin is configured and the wiring checked, before anything may be
  // written (plugins open their files in start()): where the output directory is taken.
  std::function<void()> prepare_output;
  // Signals a person sends that the experiment must honour (hebbsim teach: control.request,
  // the hand-over button): some plugin must read each, or the run is refused at load.
  std::vector<std::string> controls;
  Profile* profile = nullptr;  // when set: the run's CPU time per part (profile/profile.hpp)
  bool blank_images = false;   // cameras see black: checking an experiment needs no GL
};

struct RunResult {
  std::vector<PhaseResult> phases;
  double simulated_s = 0;
  double wall_s = 0;
  std::string stopped_early;  // why the run ended before its phases did, if it did
};

// How an attempt ended (Session::advance).
struct AttemptEnd {
  bool success = false;
  std::string reason;
  double duration_s = 0, robot_from_s = -1, stopped_at_s = -1;   // < 0: never
  std::vector<std::pair<std::string, std::string>> annotations;  // the task's columns
};

// One experiment, set up: the world built, every plugin created, configured (its wiring
// checked) and started. Setting up is what `hebbsim validate` does, so plugins' own checks
// run there too.
class Session {
 public:
  Session(const ExperimentSpec& spec, RunOptions options);
  ~Session();
  // Runs every phase, writing attempts.csv, trajectories.csv, summary.json and the
  // plugins' own files into options.out_dir (which must exist).
  RunResult run();
  // Step by step, the way hebbsim.Env drives a run: begin attempt `index` of phase `phase`
  // (by position in the experiment). The run's attempts before it begin first, nothing
  // stepped, so that choices that carry over from attempt to attempt (a balanced order of
  // targets) are those of a run; one under way is given up (a failure). `takeover_s`: the
  // robot may act from then on, instead of from the phase's takeover_s. Throws
  // std::logic_error for an attempt this session has passed.
  void begin_attempt(int phase, int index, std::optional<double> takeover_s = std::nullopt);
  // Runs ticks until the networks of the next control tick are due (true: the bus is as
  // they read it, and a network's command set now is the one the arbiter sees) or the
  // attempt has ended (false: every plugin's end_attempt has run, attempt_end() says how).
  // A control tick in which the attempt ends pauses too (attempt_ending(): these are its
  // last inputs, and the next advance() ends it).
  bool advance();
  bool attempt_ending() const;
  const AttemptInfo& attempt() const;
  AttemptEnd attempt_end() const;
  SimWorld* world();
  const Bus& bus() const;  // after start: every signal with its channels
  const std::vector<PluginWiring>& wiring() const;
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

// A whole run into `dir` (run_dir.hpp: planned before, taken once the experiment is set up,
// so that a bad one leaves an earlier run's outputs as they were; options.out_dir becomes
// dir.writes_into()): config.resolved.yaml, graph.dot, the run's outputs, the artefacts put in
// place (`finish`: the dataset, the video), then status.json complete and the directory in
// place — or failed (the error rethrown), or interrupted by a signal (Interrupted rethrown).
// What `hebbsim run` and hebbsim.run() do.
class RunDir;
RunResult run_in_directory(const ExperimentSpec& spec, RunOptions options, RunDir& dir,
                           const std::vector<std::function<void()>>& finish = {});

}  // namespace hebbsim
