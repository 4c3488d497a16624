#include "sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <hebbsim/files.hpp>
#include <iostream>

#include "cli/commands.hpp"
#include "run_dir.hpp"
#include "sweep_run.hpp"
#ifdef HEBBSIM_WITH_MPI
#include "cli/sweep_mpi.hpp"
#endif

namespace fs = std::filesystem;

namespace hebbsim::cli {

namespace {

// Started by mpirun or srun --mpi=... (OpenMPI, MPICH/PMI, PMIx): then ranks share the sweep.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

// srun without an MPI plugin starts independent tasks: each would run the whole sweep.
int srun_tasks() {
  const char* tasks = std::getenv("SLURM_NTASKS");
  return std::getenv("SLURM_STEP_ID") && tasks ? std::atoi(tasks) : 0;
}

// The rank an MPI launcher gave this process (0 without one).
int rank_from_environment() {
  for (const char* v : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"})
    if (const char* r = std::getenv(v)) return std::atoi(r);
  return 0;
}

// Says what to do about the runs not finished (named already): `finish`, the command that
// runs them; 1 when there are some.
int report_missing(const std::vector<std::string>& missing, const std::string& out,
                   const std::string& finish) {
  if (missing.empty()) return 0;
  std::cerr << missing.size() << " runs not finished (logs under " << out
            << "/runs); to finish them: " << finish << "\n";
  return kExitFailure;
}

// `s` as one word of a POSIX shell command line.
std::string shell_word(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-+=./:,@") == std::string::npos)
    return s;
  std::string quoted = "'";
  for (char c : s) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// Staging directories (seedN.partial, seedN.partial-rR) and their logs that earlier tries of
// `run` left: under the sweep's exclusive lock, no live process writes them.
std::vector<fs::path> staging_left(const PlannedRun& run) {
  const fs::path dir(run.dir);
  const std::string prefix = dir.filename().string() + ".partial";
  std::vector<fs::path> left;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir.parent_path(), ec))
    if (e.path().filename().string().rfind(prefix, 0) == 0) left.push_back(e.path());
  std::sort(left.begin(), left.end());
  return left;
}

// After a sweep and in --gather: a finished run's leftover staging is removed; an unfinished
// run's is named (its log says what happened).
void tidy_staging(const std::vector<PlannedRun>& plan, bool tell) {
  for (const PlannedRun& r : plan)
    for (const fs::path& p : staging_left(r)) {
      const bool done = run_done(r.dir);
      if (done) fs::remove_all(p);
      if (tell)
        std::cerr << (done ? "removed " + p.string() + " (left by an earlier try; the run is done)"
                           : "left by an unfinished try: " + p.string())
                  << "\n";
    }
}

std::vector<std::string> not_done(const SweepSpec& spec, const std::vector<PlannedRun>& plan) {
  std::vector<std::string> missing;
  for (const PlannedRun& r : plan)
    if (!run_done(r.dir)) missing.push_back(r.name(spec));
  return missing;
}

// --only INDEX: one run, for a job array task. Its input run must be finished already.
int run_only(const SweepSpec& spec, const std::vector<PlannedRun>& plan, long index,
             const SweepOptions& options) {
  if (index < 0 || static_cast<size_t>(index) >= plan.size())
    throw ConfigError({"<command line: --only>", 0, 0},
                      plan.empty() ? fmt::format("--only {}: the sweep has no runs", index)
                                   : fmt::format("--only {}: the sweep has runs 0 to {}", index,
                                                 plan.size() - 1));
  const PlannedRun& r = plan[static_cast<size_t>(index)];
  if (run_done(r.dir)) {
    std::cerr << r.name(spec) << ": already done\n";
    return 0;
  }
  for (int n : r.needs())
    if (!run_done(plan[static_cast<size_t>(n)].dir)) {
      std::cerr << fmt::format("{} needs {} (run {}) finished first\n", r.name(spec),
                               plan[static_cast<size_t>(n)].name(spec), n);
      return kExitFailure;
    }
  // Job array tasks share the sweep (a shared lock) but not a run (its own).
  FileLock sweep(options.out_dir + "/sweep.lock", false, "sweep directory " + options.out_dir);
  fs::create_directories(fs::path(r.dir).parent_path());
  FileLock run(r.dir + ".lock", true, "run " + r.dir);
  catch_stop_signals();
  LocalRunner runner(plan, options);
  runner.start(static_cast<size_t>(index));
  auto e = runner.reap(true);
  const bool ok = e && e->outcome == Outcome::Done;
  std::cerr << fmt::format("{}: {}\n", r.name(spec), ok ? "done" : "FAILED");
  return ok ? 0 : kExitFailure;
}

struct SweepArgs {
  std::string file, out;
  int seeds = 0, jobs = 1;
  std::vector<std::string> plugin_paths;
  bool quiet = false, list = false, gather = false;
  std::optional<long> only;
  double heartbeat_s = 2, rank_timeout_s = 60;
};

// --list. needs: the runs that must finish first ("-": none); done: finished already (a job
// array resubmits only what is not).
int list_runs(const SweepSpec& spec, const std::vector<PlannedRun>& plan) {
  std::cout << "index\tlevel\tstudy\tcell\tseed\tdir\tneeds\tdone\n";
  for (size_t i = 0; i < plan.size(); ++i) {
    std::string needs;
    for (int n : plan[i].needs()) needs += (needs.empty() ? "" : ",") + std::to_string(n);
    std::cout << fmt::format("{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\n", i, plan[i].level,
                             plan[i].study->name, spec.cells[plan[i].cell].dir, plan[i].seed,
                             plan[i].dir, needs.empty() ? "-" : needs,
                             run_done(plan[i].dir) ? "yes" : "no");
  }
  return 0;
}

// The command that finishes the sweep: this one, without --gather.
std::string finishing_command(const SweepArgs& args) {
  std::string finish = "hebbsim sweep " + shell_word(args.file) + " --out " + shell_word(args.out);
  if (args.seeds > 0) finish += " --seeds " + std::to_string(args.seeds);
  if (args.jobs > 1) finish += " --jobs " + std::to_string(args.jobs);
  for (const std::string& p : args.plugin_paths) finish += " --plugin-path " + shell_word(p);
  return finish;
}

// Every run not finished: over MPI ranks when an MPI launcher started us, else as processes
// here. `report` says what is missing.
int run_all(const SweepSpec& spec, const std::vector<PlannedRun>& plan, const SweepArgs& args,
            const SweepOptions& options,
            const std::function<int(const std::vector<std::string>&)>& report) {
  if (launched_by_mpi()) {
#ifdef HEBBSIM_WITH_MPI
    return run_sweep_mpi(spec, plan, options, {args.heartbeat_s, args.rank_timeout_s}, report);
#else
    (void)args;
    throw ConfigError({"<environment>", 0, 0},
                      "started by an MPI launcher, but this hebbsim was built without MPI "
                      "(install libopenmpi-dev and configure again): every rank would run "
                      "the whole sweep");
#endif
  }
  if (srun_tasks() > 1)
    throw ConfigError({"<environment>", 0, 0},
                      fmt::format("srun started {} tasks without MPI: use `srun --mpi=pmix` "
                                  "(each task would run the whole sweep)",
                                  srun_tasks()));
  catch_stop_signals();
  LocalPool pool(plan, options);
  const std::vector<std::string> missing = coordinate(spec, plan, pool, options);
  tidy_staging(plan, options.progress);  // what earlier tries of the runs now done left
  return report(missing);
}

// `hebbsim sweep`: --list, --only, --gather or the whole sweep.
int sweep_command(const SweepArgs& args) {
  catch_stop_signals();  // from the start: a signal while loading still stops it cleanly
  SweepSpec spec = load_sweep(args.file, args.plugin_paths);
  SweepOptions options;
  options.out_dir = args.out;
  options.seeds = args.seeds > 0 ? args.seeds : spec.seeds;
  options.jobs = args.jobs;
  options.plugin_paths = args.plugin_paths;
  options.progress = !args.quiet;
  options.hebbsim_exe = fs::read_symlink("/proc/self/exe").string();
  const std::vector<PlannedRun> plan = plan_sweep(spec, options.out_dir, options.seeds);
  if (args.list) return list_runs(spec, plan);
  fs::create_directories(options.out_dir + "/runs");
  // A run stored with other settings than the file's now is never counted, nor redone
  // silently: the user decides.
  if (args.only) {
    // A job array task checks its own run and what it needs, not every run of the sweep.
    std::vector<int> which;
    if (*args.only >= 0 && static_cast<size_t>(*args.only) < plan.size()) {
      which = plan[static_cast<size_t>(*args.only)].needs();
      which.push_back(static_cast<int>(*args.only));
    }
    if (!which.empty()) refuse_unusable_runs(spec, plan, which);
    return run_only(spec, plan, *args.only, options);
  }
  refuse_unusable_runs(spec, plan);
  // One sweep at a time owns the directory (on a cluster: rank 0).
  std::unique_ptr<FileLock> lock;
  if (rank_from_environment() == 0)
    lock = std::make_unique<FileLock>(options.out_dir + "/sweep.lock", true,
                                      "sweep directory " + options.out_dir);
  const std::string finish = finishing_command(args);
  // The table, then what to do about runs not finished (flushed: under MPI a kill may follow).
  auto report = [&](const std::vector<std::string>& missing) {
    std::cout << read_file(options.out_dir + "/table.md", 16 << 20) << std::flush;
    return report_missing(missing, options.out_dir, finish);
  };
  if (args.gather) {
    if (lock) tidy_staging(plan, true);
    write_sweep_tables(spec, options.out_dir, options.seeds);
    const std::vector<std::string> missing = not_done(spec, plan);
    print_not_finished(missing);
    return report(missing);
  }
  return run_all(spec, plan, args, options, report);
}

}  // namespace

Action add_sweep(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sweep",
      "run every study of a sweep file (x its grid) over N seeds: as parallel processes, over "
      "MPI ranks (mpirun -n N hebbsim sweep ...) or one run at a time (--only); resumably; "
      "write results.csv and table.md");
  auto args = std::make_shared<SweepArgs>();
  cmd->add_option("sweep", args->file, "sweep YAML file (e.g. configs/paper.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "output directory; re-running with the same one resumes")
      ->required();
  cmd->add_option("--seeds", args->seeds, "seeds per study (default: the sweep file's)")
      ->check(whole_number(1, 1000000));
  cmd->add_option("--jobs,-j", args->jobs, "runs in parallel (processes; under MPI, per rank)")
      ->check(whole_number(1, 4096));
  cmd->add_option("--plugin-path", args->plugin_paths,
                  "directory searched first for plugins, repeatable");
  cmd->add_flag("--quiet", args->quiet, "no progress lines");
  auto* list = cmd->add_flag("--list", args->list,
                             "print the runs (index, level, study, grid cell, seed, directory)");
  auto* only = cmd->add_option("--only", args->only,
                               "run only the run with this index (a job array's task id); "
                               "write no tables")
                   ->excludes(list);
  cmd->add_flag("--gather", args->gather,
                "write the tables from the finished runs and name the missing ones; run nothing")
      ->excludes(list)
      ->excludes(only);
#ifdef HEBBSIM_WITH_MPI
  cmd->add_option("--heartbeat", args->heartbeat_s, "MPI: seconds between heartbeats")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--rank-timeout", args->rank_timeout_s,
                  "MPI: a rank silent this many seconds is given up, its runs queued again")
      ->check(CLI::PositiveNumber);
#endif
  return [args]() { return sweep_command(*args); };
}

}  // namespace hebbsim::cli
