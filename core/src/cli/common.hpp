// What several subcommands share: the options that pick an experiment, and loading it
// with errors printed the way editors jump to them (FILE:LINE:COL: error: ...).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "experiment.hpp"
#include "run_dir.hpp"
#include "runner.hpp"

namespace hebbsim::cli {

struct ExperimentArgs {
  std::string file;
  std::vector<std::string> sets;
  std::vector<std::string> plugin_paths;
  std::optional<std::string> seed;  // parsed as a 64-bit unsigned number, like seed:
  std::string load_weights;

  void add_to(CLI::App& cmd, bool with_seed = true, bool required = true);
  // Load and check; prints the error and returns nullopt on bad input. `adapt`, when given,
  // may change the merged experiment before it is checked.
  std::optional<ExperimentSpec> load(
      const std::function<void(Node& config, const ExperimentSpec& as_written)>& adapt = {}) const;
};

// A private directory for a command that keeps no outputs (validate, describe, render,
// reach): what plugins open in start() goes there, not into a shared /tmp, and it is removed
// afterwards.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The experiment set up for such a command: every check runs, no progress lines, and the
// plugins write into a ScratchDir, removed after the session. `blank_images`: the cameras
// see black, for a command that needs no picture.
class ScratchSession {
 public:
  ScratchSession(const ExperimentSpec& spec, bool blank_images);
  Session& operator*() { return session_; }
  Session* operator->() { return &session_; }

 private:
  static RunOptions options(const ScratchDir& scratch, bool blank_images);
  ScratchDir scratch_;  // before session_: made first, removed last
  Session session_;
};

// The output directory: --out, or out/EXPERIMENT.
std::string output_dir(const std::string& out, const ExperimentSpec& spec);

// Sets the session up (every check runs), takes `dir` (run_dir.hpp: a lock, status.json;
// options.out_dir is dir.writes_into()), writes config.resolved.yaml and graph.dot, runs,
// puts the artefacts in place (`finish`, e.g. the video and the dataset), then the directory
// (or marks it failed, or interrupted by a signal), and prints each phase's successes.
RunResult run_and_print(const ExperimentSpec& spec, RunOptions options, RunDir& dir,
                        const std::vector<std::function<void()>>& finish = {});

}  // namespace hebbsim::cli
