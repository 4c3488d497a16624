#include "cli/sweep_mpi.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <cstdint>
#include <ctime>
#include <deque>
#include <iostream>
#include <map>

#include "bench/bench.hpp"
#include "sweep_run.hpp"

namespace hebbsim::cli {

namespace {

enum Tag { kRun = 1, kStop, kBeat, kEnded };

struct EndedMessage {
  std::int64_t run;
  std::int64_t outcome;
  double seconds;
};

// Polls sleep longer the longer nothing happens: quick to answer while runs end, idle
// while they go on (a child's end interrupts the sleep: SIGCHLD).
class Backoff {
 public:
  explicit Backoff(double max_s) : max_s_(max_s) {}
  void reset() { s_ = 1e-4; }
  void sleep() {
    timespec t{0, static_cast<long>(s_ * 1e9)};
    nanosleep(&t, nullptr);
    s_ = std::min(2 * s_, max_s_);
  }

 private:
  double s_ = 1e-4, max_s_;
};

// A message waiting from `source` (or any rank), with its tag and sender.
bool probe(int source, MPI_Status& status) {
  int flag = 0;
  MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  return flag != 0;
}

void send_empty(int rank, Tag tag) { MPI_Send(nullptr, 0, MPI_BYTE, rank, tag, MPI_COMM_WORLD); }

// Rank 0's view: slot s is rank s / jobs; its own slots run children here.
class MpiPool : public Pool {
 public:
  MpiPool(const std::vector<PlannedRun>& plan, const SweepOptions& options,
          const MpiSettings& settings, int ranks)
      : runner_(plan, options, "-r0"),
        settings_(settings),
        jobs_(options.jobs),
        ranks_(ranks),
        heard_(static_cast<size_t>(ranks), seconds_now()) {}
  // Stop carries whether a rank was lost: then nobody finalizes (it would wait for that rank).
  // After a stop signal nothing is sent: the launcher signalled every rank (a send to one it
  // has killed may block), and a rank it did not signal stops when rank 0 falls silent.
  ~MpiPool() override {
    if (stop_requested()) return;
    const std::int64_t lost_any = this->lost_any();
    for (int r = 1; r < ranks_; ++r)
      if (!lost(r)) MPI_Send(&lost_any, 1, MPI_INT64_T, r, kStop, MPI_COMM_WORLD);
  }
  bool lost_any() const {
    for (int r = 1; r < ranks_; ++r)
      if (lost(r)) return true;
    return false;
  }
  int slots() const override { return ranks_ * jobs_; }
  bool alive(int slot) const override { return !lost(slot / jobs_); }
  std::string where(int slot) const override { return fmt::format(" on rank {}", slot / jobs_); }

  void start(int slot, size_t run) override {
    slot_of_[run] = slot;
    const int rank = slot / jobs_;
    if (rank == 0) return runner_.start(run);
    const std::int64_t r = static_cast<std::int64_t>(run);
    MPI_Send(&r, 1, MPI_INT64_T, rank, kRun, MPI_COMM_WORLD);
  }

  std::optional<std::pair<int, Ended>> wait() override {
    Backoff backoff(0.005);
    while (!stop_requested()) {
      if (!events_.empty()) {
        auto e = events_.front();
        events_.pop_front();
        return e;
      }
      if (auto e = runner_.reap(false)) return take(*e);
      MPI_Status status;
      if (probe(MPI_ANY_SOURCE, status)) {
        backoff.reset();
        const int rank = status.MPI_SOURCE;
        EndedMessage m{};
        MPI_Recv(&m, sizeof m, MPI_BYTE, rank, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (lost(rank)) continue;  // it was given up: its runs are queued elsewhere
        heard_[static_cast<size_t>(rank)] = seconds_now();
        if (status.MPI_TAG == kEnded)
          return take({static_cast<size_t>(m.run), static_cast<Outcome>(m.outcome), m.seconds, ""});
        continue;
      }
      keep_in_touch();
      backoff.sleep();
    }
    return std::nullopt;
  }

 private:
  bool lost(int rank) const { return rank > 0 && heard_[static_cast<size_t>(rank)] < 0; }

  std::pair<int, Ended> take(const Ended& e) {
    const int slot = slot_of_.at(e.run);
    slot_of_.erase(e.run);
    return {slot, e};
  }

  // Heartbeats out; a rank not heard from for timeout_s is lost with its runs.
  void keep_in_touch() {
    const double now = seconds_now();
    if (now - last_beat_ >= settings_.heartbeat_s) {
      last_beat_ = now;
      for (int r = 1; r < ranks_; ++r)
        if (!lost(r)) send_empty(r, kBeat);
    }
    for (int r = 1; r < ranks_; ++r) {
      if (lost(r) || now - heard_[static_cast<size_t>(r)] < settings_.timeout_s) continue;
      std::cerr << fmt::format("rank {} has not answered for {:.0f} s: given up\n", r,
                               now - heard_[static_cast<size_t>(r)]);
      heard_[static_cast<size_t>(r)] = -1;
      for (auto it = slot_of_.begin(); it != slot_of_.end();) {
        if (it->second / jobs_ == r)
          events_.push_back({it->second, {it->first, Outcome::Lost, 0, ""}}),
              it = slot_of_.erase(it);
        else
          ++it;
      }
    }
  }

  LocalRunner runner_;
  const MpiSettings& settings_;
  int jobs_, ranks_;
  std::vector<double> heard_;  // when each rank last spoke; < 0: lost
  double last_beat_ = 0;
  std::map<size_t, int> slot_of_;
  std::deque<std::pair<int, Ended>> events_;
};

// Every other rank: run what rank 0 hands out, up to --jobs at once, until it says stop.
// Returns whether to finalize MPI (not when a rank was lost, nor after a signal).
bool serve(const std::vector<PlannedRun>& plan, const SweepOptions& options,
           const MpiSettings& settings, int rank) {
  LocalRunner runner(plan, options, fmt::format("-r{}", rank));
  Backoff backoff(0.02);
  double heard = seconds_now(), last_beat = 0;
  while (!stop_requested()) {
    if (auto e = runner.reap(false)) {
      EndedMessage m{static_cast<std::int64_t>(e->run), static_cast<std::int64_t>(e->outcome),
                     e->seconds};
      MPI_Send(&m, sizeof m, MPI_BYTE, 0, kEnded, MPI_COMM_WORLD);
      last_beat = seconds_now();
      backoff.reset();
      continue;
    }
    MPI_Status status;
    if (probe(0, status)) {
      heard = seconds_now();
      std::int64_t run = -1;
      MPI_Recv(&run, 1, MPI_INT64_T, 0, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (status.MPI_TAG == kStop) return run == 0;
      if (status.MPI_TAG == kRun) runner.start(static_cast<size_t>(run)), backoff.reset();
      continue;
    }
    const double now = seconds_now();
    if (now - heard > settings.timeout_s) {
      std::cerr << fmt::format("rank {}: rank 0 has not answered for {:.0f} s; stopping\n", rank,
                               now - heard);
      return false;
    }
    if (now - last_beat >= settings.heartbeat_s) send_empty(0, kBeat), last_beat = now;
    backoff.sleep();
  }
  return false;
}

}  // namespace

int run_sweep_mpi(const SweepSpec& spec, const std::vector<PlannedRun>& plan,
                  const SweepOptions& options, const MpiSettings& settings,
                  const std::function<int(const std::vector<std::string>& missing)>& report) {
  MPI_Init(nullptr, nullptr);
  // A peer that died makes a call fail, not abort this rank before it has reported.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  catch_stop_signals();
  if (rank != 0) {
    if (serve(plan, options, settings, rank)) MPI_Finalize();
    return 0;
  }
  if (options.progress)
    std::cerr << fmt::format("{} runs over {} ranks, {} at a time on each\n", plan.size(), size,
                             options.jobs);
  int exit_code = 0;
  bool finalize = false;
  {
    MpiPool pool(plan, options, settings, size);
    exit_code = report(coordinate(spec, plan, pool, options));
    // After a stop signal or a lost rank, a finalize would wait for ranks that are gone.
    finalize = !stop_requested() && !pool.lost_any();
  }
  if (finalize) MPI_Finalize();
  return exit_code;
}

}  // namespace hebbsim::cli
