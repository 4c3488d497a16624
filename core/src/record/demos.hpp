// Demonstrations as a dataset: every attempt of a run, sample by sample at the control rate,
// as the networks read the bus (every signal: sensors, task labels, the teacher's and the
// arm's commands, who acts), with its outcome — in HDF5, in the layout robomimic uses:
//
//   /data                       attrs: total, format ("hebbsim.demos/1"), env_args (JSON:
//                               experiment, seed, the resolved configuration)
//   /data/demo_N                attrs: num_samples, number, phase, index, learn, hypothesis,
//                               takeover_s, time_limit_s, tasks (JSON), success, reason,
//                               robot_from_s, stopped_at_s
//   /data/demo_N/time           (T) seconds into the attempt
//   /data/demo_N/obs/SIGNAL     (T x channels) float64; attr channels (JSON: name, min, max,
//                               neurons, unit)
//   /data/demo_N/actions        (T x joints) the teacher's command, deg/s
//   /data/demo_N/rewards        (T) 1 at the last sample of a successful attempt
//   /data/demo_N/dones          (T) 1 at the last sample
//
// `hebbsim run --record FILE.h5` writes it; `hebbsim replay FILE.h5 EXPERIMENT` trains an
// experiment's networks from it (DemoFile) and runs its test phases.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "runner.hpp"

namespace hebbsim {

class DemoRecorder : public RunObserver {
 public:
  // Creates `path` (replacing it); `config` is the resolved experiment, kept in env_args.
  DemoRecorder(const std::string& path, const ExperimentSpec& spec);
  ~DemoRecorder() override;
  void on_network_inputs(const TickView& view) override;
  void on_attempt_end(const AttemptResult& result, SimWorld* world) override;
  int demos() const { return demos_; }

 private:
  struct File;
  std::unique_ptr<File> file_;
  std::string teacher_signal_;
  std::vector<double> times_;
  std::vector<std::string> names_;  // the signals, fixed at the first sample
  std::map<std::string, std::vector<Channel>> channels_;
  std::map<std::string, std::vector<double>> rows_;  // signal -> samples x channels, flat
  int demos_ = 0;
};

// A dataset read back, for replay: its demonstrations by phase, in recorded order.
class DemoFile : public ReplaySource {
 public:
  explicit DemoFile(const std::string& path);  // throws std::runtime_error naming the file
  const std::vector<ReplayDemo>* demos(const std::string& phase) const override;
  int total() const { return total_; }

 private:
  std::map<std::string, std::vector<ReplayDemo>> by_phase_;
  int total_ = 0;
};

}  // namespace hebbsim
