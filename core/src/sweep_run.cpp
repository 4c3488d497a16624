#include "sweep_run.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bench/bench.hpp"
#include "interrupt.hpp"
#include "run_dir.hpp"
#include "runner.hpp"

namespace fs = std::filesystem;

namespace hebbsim {

namespace {

extern "C" void on_child_signal(int) {}

// fork + exec rather than posix_spawn: the child must ask for PR_SET_PDEATHSIG itself.
pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot fork: ") + std::strerror(errno));
  if (pid == 0) {
    // Only async-signal-safe calls from here on.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);  // the parent died before prctl
    for (int s : {SIGINT, SIGTERM, SIGHUP}) signal(s, SIG_DFL);
    const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = open("/dev/null", O_RDONLY);
    if (out < 0 || in < 0) _exit(127);
    dup2(in, 0), dup2(out, 1), dup2(out, 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

double cpu_seconds_of_this_process() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

}  // namespace

void catch_stop_signals() {
  catch_interrupts();
  struct sigaction sa {};
  sa.sa_handler = on_child_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking waitpid returns EINTR
  sigaction(SIGCHLD, &sa, nullptr);
}

bool stop_requested() { return interrupted(); }

std::string staging_dir(const PlannedRun& run, const std::string& tag) {
  return run.dir + ".partial" + tag;
}

void LocalRunner::start(size_t run) {
  const PlannedRun& r = plan_[run];
  const std::string staging = staging_dir(r, tag_);
  fs::remove_all(staging);
  fs::create_directories(staging);
  // A run that learns from another's demonstrations replays them (hebbsim replay).
  std::vector<std::string> args = {options_.hebbsim_exe};
  if (r.demos_run >= 0)
    args.insert(args.end(), {"replay", plan_[static_cast<size_t>(r.demos_run)].dir + "/demos.h5"});
  else
    args.push_back("run");
  args.insert(args.end(),
              {r.study->experiment, "--quiet", "--seed", std::to_string(r.seed), "--out", staging});
  for (const auto& s : r.sets) args.insert(args.end(), {"--set", s});
  for (const auto& p : options_.plugin_paths) args.insert(args.end(), {"--plugin-path", p});
  if (r.weights_run >= 0)
    args.insert(args.end(), {"--load-weights", plan_[static_cast<size_t>(r.weights_run)].dir + "/" +
                                                   r.study->weights_file});
  if (r.records_demos)
    args.insert(args.end(), {"--record", staging + "/demos.h5", "--record-learning"});
  children_[spawn(args, staging + ".log")] = {run, seconds_now()};
}

std::optional<Ended> LocalRunner::reap(bool wait) {
  while (!children_.empty()) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, wait ? 0 : WNOHANG);
    if (pid == 0) return std::nullopt;
    if (pid < 0) {
      if (errno == EINTR && !interrupted()) continue;
      return std::nullopt;
    }
    auto it = children_.find(pid);
    if (it == children_.end()) continue;
    Ended e{it->second.run, Outcome::Failed, seconds_now() - it->second.started, ""};
    children_.erase(it);
    const PlannedRun& r = plan_[e.run];
    if (WIFSIGNALED(status)) {
      e.outcome = Outcome::Killed;
      e.why =
          fmt::format("killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
    } else if (WEXITSTATUS(status) == 0 && run_done(staging_dir(r, tag_))) {
      publish(r);
      e.outcome = Outcome::Done;
    } else {
      e.why = fmt::format("exit code {}", WEXITSTATUS(status));
    }
    if (e.outcome != Outcome::Done) mark_failed(r, e.why);
    return e;
  }
  return std::nullopt;
}

void LocalRunner::publish(const PlannedRun& r) {
  const std::string staging = staging_dir(r, tag_);
  if (run_done(r.dir)) {  // a copy given up on another rank finished first: the same bytes
    fs::remove_all(staging);
    fs::remove(staging + ".log");
    return;
  }
  write_file_atomically(staging + "/sweep_run.json", sweep_run_json(r));
  fs::rename(staging + ".log", staging + "/log.txt");
  // The run directory appears whole (what was there is not a complete run: refuse_unusable_runs
  // let it through).
  StagedOutput(r.dir, staging, true).commit();
}

void LocalRunner::mark_failed(const PlannedRun& r, const std::string& why) const {
  const std::string staging = staging_dir(r, tag_);
  try {
    const nlohmann::json status = read_json_file(staging + "/status.json");
    const std::string said = status.value("status", "");
    if (said == "failed" || said == "interrupted") return;  // the run's own word says more
  } catch (const std::exception&) {
    // None, or cut: the run ended before it could say anything.
  }
  try {
    write_file_atomically(
        staging + "/status.json",
        nlohmann::ordered_json{{"status", "failed"}, {"error", why}}.dump(2) + "\n");
  } catch (const std::exception&) {
    // The staging directory is never counted, marked or not.
  }
}

void LocalRunner::stop_all() {
  for (const auto& [pid, child] : children_) kill(pid, SIGTERM);
  for (const auto& [pid, child] : children_) {
    waitpid(pid, nullptr, 0);
    mark_failed(plan_[child.run], "stopped: the sweep was interrupted (SIGINT or SIGTERM)");
  }
  children_.clear();
}

void LocalPool::start(int slot, size_t run) {
  runner_.start(run);
  slot_of_[run] = slot;
}

std::optional<std::pair<int, Ended>> LocalPool::wait() {
  auto e = runner_.reap(true);
  if (!e) return std::nullopt;
  const int slot = slot_of_.at(e->run);
  slot_of_.erase(e->run);
  return std::pair{slot, *e};
}

void print_not_finished(const std::vector<std::string>& names) {
  for (const auto& n : names) std::cerr << "not finished: " << n << "\n";
}

namespace {

// coordinate()'s book: each run's state, tries and the slot it must avoid, the free slots,
// and the figures of the progress lines and of sweep_timing.json.
class Coordinator {
 public:
  Coordinator(const SweepSpec& spec, const std::vector<PlannedRun>& plan, Pool& pool,
              const SweepOptions& options)
      : spec_(spec), plan_(plan), pool_(pool), options_(options), total_(plan.size()) {
    state_.assign(total_, Pending);
    tries_.assign(total_, 0);
    avoid_.assign(total_, -1);
    lost_.assign(total_, false);
    for (size_t i = 0; i < total_; ++i)
      if (run_done(plan_[i].dir)) state_[i] = Done, ++finished_;
    if (options_.progress && finished_)
      std::cerr << fmt::format("resuming: {} of {} runs already done\n", finished_, total_);
    write_tables();
    // Longest expected first (the cost includes the runs waiting on it); ties in plan order.
    order_.resize(total_);
    for (size_t i = 0; i < total_; ++i) order_[i] = i;
    std::stable_sort(order_.begin(), order_.end(),
                     [&](size_t a, size_t b) { return plan_[a].cost > plan_[b].cost; });
    for (int s = pool_.slots() - 1; s >= 0; --s) free_slots_.push_back(s);
    t0_ = seconds_now();
    cpu0_ = cpu_seconds_of_this_process();
  }

  // Runs every run, as slots free up; the names of those not finished.
  std::vector<std::string> run() {
    bool interrupted = false;
    while (true) {
      for (size_t f = free_slots_.size(); f-- > 0;) {
        const int slot = free_slots_[f];
        if (!pool_.alive(slot) || start_on(slot))
          free_slots_.erase(free_slots_.begin() + static_cast<long>(f));
      }
      if (running_ == 0) break;
      auto ended = pool_.wait();
      if (!ended) {
        interrupted = true;
        break;
      }
      on_end(ended->first, ended->second);
    }
    return finish(interrupted);
  }

 private:
  enum State { Pending, Running, Done, Failed };

  // The tables always hold the runs finished so far: a launcher that kills the sweep (mpirun
  // does, tens of ms after its SIGTERM, when one rank dies) leaves them current. Rewritten
  // when a run ends, unless the last rewrite took more than a tenth of the time since.
  void write_tables() {
    tables_at_ = seconds_now();
    write_sweep_tables(spec_, options_.out_dir, options_.seeds);
    tables_took_ = seconds_now() - tables_at_;
  }

  // Starts the longest ready run on `slot`; false when none is ready. A run whose
  // prerequisite failed is skipped (failed) on the way.
  bool start_on(int slot) {
    for (size_t i : order_) {
      if (state_[i] != Pending || (avoid_[i] == slot && pool_.slots() > 1)) continue;
      const std::vector<int> needs = plan_[i].needs();
      auto failed = std::find_if(needs.begin(), needs.end(),
                                 [&](int n) { return state_[static_cast<size_t>(n)] == Failed; });
      if (failed != needs.end()) {
        state_[i] = Failed, ++finished_;
        std::cerr << fmt::format("{}: skipped, {} did not finish\n", plan_[i].name(spec_),
                                 plan_[static_cast<size_t>(*failed)].name(spec_));
        continue;
      }
      if (std::any_of(needs.begin(), needs.end(),
                      [&](int n) { return state_[static_cast<size_t>(n)] != Done; }))
        continue;
      pool_.start(slot, i);
      state_[i] = Running, ++running_, ++started_, ++tries_[i];
      return true;
    }
    return false;
  }

  // A run ended on `slot`: done, queued again once (killed, or lost with its rank) or failed.
  void on_end(int slot, const Ended& e) {
    if (e.outcome != Outcome::Lost) free_slots_.push_back(slot);
    --running_;
    busy_s_ += e.seconds;
    const PlannedRun& r = plan_[e.run];
    std::string what, counts;
    if (e.outcome == Outcome::Done) {
      state_[e.run] = Done, ++finished_;
      done_cost_ += r.cost;
      // A run tried again says where its first try ended, beside where this one ran.
      what = avoid_[e.run] >= 0 && tries_[e.run] > 1
                 ? fmt::format("done (again: its first try{} was {})", pool_.where(avoid_[e.run]),
                               lost_[e.run] ? "lost with its rank" : "killed")
                 : "done";
      if (seconds_now() - tables_at_ > 10 * tables_took_) write_tables();
    } else if (e.outcome != Outcome::Failed && tries_[e.run] < 2) {
      state_[e.run] = Pending, avoid_[e.run] = slot, lost_[e.run] = e.outcome == Outcome::Lost;
      what = e.outcome == Outcome::Lost
                 ? "lost with its rank, queued again"
                 : (e.why.empty() ? "killed by a signal" : e.why) + ", queued again";
    } else {
      state_[e.run] = Failed, ++finished_;
      what = "FAILED" + (e.why.empty() ? std::string() : " (" + e.why + ")");
      counts = ", log: " + r.dir + ".partial*.log";
    }
    if (!options_.progress) return;
    if (e.outcome == Outcome::Done)
      for (const ConditionSpec& c : r.study->conditions) {
        auto [k, n] = phase_counts(r.dir, c.phase);
        counts += fmt::format(" {} {}/{}", c.name, k, n);
      }
    // Left: the expected cost still to run, at the seconds per unit of cost seen so far.
    const double rate = done_cost_ > 0 ? busy_s_ / done_cost_ : 0;
    const double eta = rate * left_cost() / pool_.slots();
    std::cerr << fmt::format(
        "[{}/{}] {} {} in {:.0f} s{}{}  ({} running, {} left; elapsed {:.0f} s, about {:.0f} s "
        "left)\n",
        finished_, total_, r.name(spec_), what, e.seconds, pool_.where(slot), counts, running_,
        total_ - finished_ - running_, seconds_now() - t0_, eta);
  }

  double left_cost() const {
    double c = 0;
    for (size_t i = 0; i < total_; ++i)
      if (state_[i] == Pending || state_[i] == Running) c += plan_[i].cost;
    return c;
  }

  // Names the runs not finished, writes the tables and sweep_timing.json.
  std::vector<std::string> finish(bool interrupted) {
    const double wall = seconds_now() - t0_, cpu = cpu_seconds_of_this_process() - cpu0_;
    // Named before anything slow: after a kill signal, the launcher's SIGKILL may be close.
    std::vector<std::string> missing;
    for (size_t i = 0; i < total_; ++i)
      if (!run_done(plan_[i].dir))
        missing.push_back(plan_[i].name(spec_) +
                          (interrupted && state_[i] == Running ? " (stopped by a signal)" : ""));
    print_not_finished(missing);
    write_tables();
    nlohmann::ordered_json timing{
        {"slots", pool_.slots()},
        {"runs_started", started_},
        {"wall_s", wall},
        {"busy_s", busy_s_},
        {"coordinator_cpu_s", cpu},
        {"coordinator_cpu_ms_per_run", started_ ? 1e3 * cpu / started_ : 0}};
    write_file_atomically(options_.out_dir + "/sweep_timing.json", timing.dump(2) + "\n");
    return missing;
  }

  const SweepSpec& spec_;
  const std::vector<PlannedRun>& plan_;
  Pool& pool_;
  const SweepOptions& options_;
  const size_t total_;
  std::vector<State> state_;
  std::vector<int> tries_, avoid_;  // avoid: the slot a run was killed on
  std::vector<bool> lost_;          // ... with its rank (MPI)
  std::vector<size_t> order_;
  std::vector<int> free_slots_;
  size_t finished_ = 0, running_ = 0, started_ = 0;
  double tables_at_ = 0, tables_took_ = 0;
  double t0_ = 0, cpu0_ = 0, busy_s_ = 0, done_cost_ = 0;
};

}  // namespace

std::vector<std::string> coordinate(const SweepSpec& spec, const std::vector<PlannedRun>& plan,
                                    Pool& pool, const SweepOptions& options) {
  return Coordinator(spec, plan, pool, options).run();
}

}  // namespace hebbsim
