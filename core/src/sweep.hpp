// A sweep: studies x grid cells x seeds, each run a `hebbsim run` child process, run on
// this machine (--jobs), over MPI ranks, or one at a time (--only, for job arrays);
// resumable; pooled into results.csv and table.md.
#pragma once

#include <hebbsim/config.hpp>
#include <string>
#include <vector>

#include "grid.hpp"

namespace hebbsim {

// One condition of a study: the phase of its experiment whose attempts count.
struct ConditionSpec {
  std::string name;             // e.g. "condition1"
  std::string phase;            // e.g. "test_4s"
  std::string label;            // what it is, for the table
  double paper = -1;            // the paper's success rate in [0, 1]; < 0 when it gives none
  bool paper_inferred = false;  // not printed in the paper: inferred from what it says
  std::string paper_note;
  std::string by;  // an attempts.csv column to break the result down by (e.g. target), or ""
};

// A difference the table states with its interval: from one condition to another.
struct Comparison {
  std::string from, to;  // condition names
};

struct StudySpec {
  std::string name;
  std::string experiment;         // absolute path
  std::vector<std::string> sets;  // extra --set overrides
  std::string weights_from;       // study whose final weights (same seed) this one starts from
  std::string weights_file;       // file name inside that study's run directory
  // Study whose demonstrations (same seed) this one's learning phases replay instead of
  // simulating them again: the two differ only in their networks. Another study: its same
  // grid cell; this study itself: its first grid cell (which simulates its own).
  std::string demos_from;
  int demos_cell(size_t cell) const;  // the cell of demos_from cell `cell` learns from, or -1
  std::vector<ConditionSpec> conditions;
  std::vector<double> cost;  // per grid cell: attempts x time limit (s), for longest-first
  // Per grid cell: the experiment as every run of it resolves it (extends:, --set, absolute
  // paths; its seed: aside), YAML. What a finished run is compared against.
  std::vector<std::string> configs;
  // Per grid cell: a hash of its scene file as it resolves (extends: followed), "" without
  // a scene. The config names the scene by path only; its contents matter as much.
  std::vector<std::string> scenes;
};

struct SweepSpec {
  std::string name;
  std::string trajectory_study, trajectory_phase;  // report: the run whose paths are drawn
  std::string pixel_weight_study;                  // report: whose pixel-counter weights (Fig. 15)
  std::string baseline_study;                      // report: plain Hebbian, beside the first study
  int seeds = 5;
  std::uint64_t first_seed = 1000;  // seeds are first_seed, first_seed + 1, ...
  std::vector<StudySpec> studies;   // in an order where weights_from and demos_from come first
  std::vector<GridAxis> grid;       // empty: no grid
  std::vector<GridCell> cells;      // the grid's points, first axis slowest; one empty cell
  std::vector<Comparison> comparisons;
};

// The most runs a sweep's plan may have: checked before it is made.
inline constexpr std::uint64_t kMaxRuns = 1000000;

// Reads and checks a sweep file: every study with every grid cell is loaded as an
// experiment (plugins from `plugin_paths` first), so that a bad grid path or value is a
// FILE:LINE:COL error before anything runs.
SweepSpec load_sweep(const std::string& path, const std::vector<std::string>& plugin_paths);

// One run of a sweep. Its index in the plan is what `--only INDEX` takes.
struct PlannedRun {
  const StudySpec* study = nullptr;
  size_t cell = 0;
  std::uint64_t seed = 0;
  std::string dir;                 // OUT/runs/STUDY[/CELL]/seedN
  std::vector<std::string> sets;   // the study's and the grid cell's --set overrides
  int weights_run = -1;            // the run whose weights this one starts from, or -1
  int demos_run = -1;              // the run whose demonstrations this one learns from, or -1
  bool records_demos = false;      // another run learns from its demonstrations
  int level = 0;                   // 0 without runs it needs, else 1 + their highest level
  std::vector<int> needs() const;  // the runs that must finish first
  double cost = 0;  // expected: the study's cost plus the longest chain of runs waiting on it
  // Of the resolved configuration, the seed and the fingerprints of the runs it needs:
  // a finished run with another one was run with other settings.
  std::string fingerprint;
  std::string name(const SweepSpec& spec) const;  // "two_button eta=0.01 seed 1000"
};

// Every run, ordered by level, then study, cell and seed: a job array can run level 0,
// then level 1, ...; the order depends only on the sweep file and --seeds.
std::vector<PlannedRun> plan_sweep(const SweepSpec& spec, const std::string& out_dir, int seeds);

bool run_done(const std::string& dir);  // status.json says complete
// Successes and attempts of one phase of a finished run, checked (run_dir.hpp).
std::pair<int, int> phase_counts(const std::string& dir, const std::string& phase);

// A run directory that may not be counted: run with other settings than the sweep file's
// now, or not what a complete run writes. Throws ConfigError naming every such run of
// `plan` and what differs; they are neither counted nor redone silently.
// `which`: only these runs of the plan (--only: the run and what it needs), else every one.
void refuse_unusable_runs(const SweepSpec& spec, const std::vector<PlannedRun>& plan,
                          const std::vector<int>& which = {});
// What a finished run of `run` stores beside its outputs (sweep_run.json).
std::string sweep_run_json(const PlannedRun& run);

struct SweepOptions {
  std::string out_dir;
  int seeds = 0;            // seeds per study (the sweep file's unless --seeds)
  int jobs = 1;             // children at once on this machine (with MPI: per rank)
  std::string hebbsim_exe;  // the executable that runs one experiment
  std::vector<std::string> plugin_paths;
  bool progress = true;
};

// Pools the finished runs into results.csv, table.md and sweep.json (also used by
// `hebbsim report`). Only finished runs count; rows depend on nothing but their outputs.
void write_sweep_tables(const SweepSpec& spec, const std::string& out_dir, int seeds);

}  // namespace hebbsim
