// A sweep: several studies (experiments) over several seeds, run as parallel processes,
// resumable, pooled into results.csv and table.md.
#pragma once

#include <hebbsim/config.hpp>
#include <map>
#include <string>
#include <vector>

namespace hebbsim {

// One condition of a study: the phase of its experiment whose attempts count.
struct ConditionSpec {
  std::string name;   // e.g. "condition1"
  std::string phase;  // e.g. "test_4s"
  std::string label;  // what it is, for the table
  double paper = -1;  // the paper's success rate in [0, 1]; < 0 when it gives none
  std::string paper_note;
};

struct StudySpec {
  std::string name;
  std::string experiment;         // absolute path
  std::vector<std::string> sets;  // extra --set overrides
  std::string weights_from;       // study whose final weights (same seed) this one starts from
  std::string weights_file;       // file name inside that study's run directory
  std::vector<ConditionSpec> conditions;
};

struct SweepSpec {
  std::string name;
  std::string trajectory_study, trajectory_phase;  // report: the run whose paths are drawn
  std::string pixel_weight_study;                  // report: whose pixel-counter weights (Fig. 15)
  std::string baseline_study;                      // report: plain Hebbian, beside the first study
  int seeds = 5;
  std::uint64_t first_seed = 1000;  // seeds are first_seed, first_seed + 1, ...
  std::vector<StudySpec> studies;   // in an order where weights_from comes first
};

SweepSpec load_sweep(const std::string& path);

struct SweepOptions {
  std::string out_dir;
  int seeds = 0;  // 0: the sweep file's
  int jobs = 1;
  std::string hebbsim_exe;  // the executable that runs one experiment
  std::vector<std::string> plugin_paths;
  bool progress = true;
};

// Runs what is not done yet (a run is done when its summary.json exists), then writes
// results.csv and table.md. Returns the number of failed runs.
int run_sweep(const SweepSpec& spec, const SweepOptions& options);

// Pools the finished runs into results.csv and table.md (also used by `hebbsim report`).
void write_sweep_tables(const SweepSpec& spec, const std::string& out_dir, int seeds);

}  // namespace hebbsim
