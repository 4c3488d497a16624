// Running a sweep's runs: `hebbsim run` children on this machine, and the coordinator that
// hands runs to slots (this machine's, or MPI ranks'), longest expected first.
#pragma once

#include <sys/types.h>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sweep.hpp"

namespace hebbsim {

// Killed: by a signal (a plugin crash, the OOM killer): worth one more try elsewhere.
// Lost: the rank running it stopped answering.
enum class Outcome { Done, Failed, Killed, Lost };

struct Ended {
  size_t run = 0;
  Outcome outcome = Outcome::Failed;
  double seconds = 0;
  std::string why;  // how a run that did not finish ended: "killed by signal 11 (...)"
};

// Where a run writes until it has succeeded: renamed to its run directory then, so that a
// run directory is always whole (a killed run leaves only this behind, its status.json
// saying how it ended). `tag` tells ranks apart: a run given up on one rank and queued again
// never shares a directory with itself. The child's output goes to STAGING.log beside it,
// and into the run directory as log.txt.
std::string staging_dir(const PlannedRun& run, const std::string& tag);

// `hebbsim run` children on this machine. Children die with the process that started them
// (PR_SET_PDEATHSIG), so a killed rank leaves no run writing behind it.
class LocalRunner {
 public:
  LocalRunner(const std::vector<PlannedRun>& plan, const SweepOptions& options,
              std::string tag = "")
      : plan_(plan), options_(options), tag_(std::move(tag)) {}
  ~LocalRunner() { stop_all(); }
  LocalRunner(const LocalRunner&) = delete;
  LocalRunner& operator=(const LocalRunner&) = delete;

  void start(size_t run);
  // A child that ended (its run published when it succeeded). With `wait`, blocks until one
  // ends; nullopt when none is running, none has ended, or a stop signal came.
  std::optional<Ended> reap(bool wait);
  size_t running() const { return children_.size(); }
  void stop_all();

 private:
  void publish(const PlannedRun& run);
  // Marks a staged run that ended without finishing (unless the run said why itself).
  void mark_failed(const PlannedRun& run, const std::string& why) const;
  struct Child {
    size_t run;
    double started;
  };
  const std::vector<PlannedRun>& plan_;
  const SweepOptions& options_;
  std::string tag_;
  std::map<pid_t, Child> children_;
};

// Where runs go: numbered slots, each running one run at a time.
class Pool {
 public:
  virtual ~Pool() = default;
  virtual int slots() const = 0;
  virtual void start(int slot, size_t run) = 0;
  // Blocks until a run ends: its slot and how. nullopt: a stop signal came.
  virtual std::optional<std::pair<int, Ended>> wait() = 0;
  virtual bool alive(int /*slot*/) const { return true; }
  virtual std::string where(int /*slot*/) const { return ""; }  // for progress: " on rank 3"
};

// --jobs N: N slots on this machine.
class LocalPool : public Pool {
 public:
  LocalPool(const std::vector<PlannedRun>& plan, const SweepOptions& options)
      : runner_(plan, options), jobs_(options.jobs) {}
  int slots() const override { return jobs_; }
  void start(int slot, size_t run) override;
  std::optional<std::pair<int, Ended>> wait() override;

 private:
  LocalRunner runner_;
  int jobs_;
  std::map<size_t, int> slot_of_;
};

// Prints "not finished: NAME" for each name, to stderr.
void print_not_finished(const std::vector<std::string>& names);

// Runs every unfinished run of `plan` on `pool` (a run killed by a signal or lost with its
// rank once more, on another slot), prints progress, keeps the tables current (rewritten as
// runs end), writes OUT/sweep_timing.json. Prints and returns the names of the runs that are
// not finished (failed, skipped, or stopped by a signal).
std::vector<std::string> coordinate(const SweepSpec& spec, const std::vector<PlannedRun>& plan,
                                    Pool& pool, const SweepOptions& options);

// SIGINT, SIGTERM and SIGHUP (what mpirun and Slurm send) stop a sweep cleanly (interrupt.hpp):
// runs in progress are ended, the tables written from what finished. SIGCHLD cuts a poll's sleep
// short.
void catch_stop_signals();
bool stop_requested();

}  // namespace hebbsim
