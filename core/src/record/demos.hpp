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

#include <memory>
#include <string>
#include <vector>

#include "runner.hpp"

namespace hebbsim {

// Both are in libhebbsim_demos (HDF5 and what it pulls in), loaded on first use
// (module.hpp): a process that records or replays nothing does not load HDF5.
class DemoRecorder : public RunObserver {
 public:
  virtual int demos() const = 0;  // demonstrations written so far
};

// A dataset read back, for replay: its demonstrations by phase, in recorded order.
class DemoFile : public ReplaySource {
 public:
  virtual int total() const = 0;
};

// Creates `path` (replacing it) at the first demonstration; `spec` is the resolved
// experiment, kept in env_args. `learning_only`: only the attempts of phases that learn,
// all that a replay reads.
std::unique_ptr<DemoRecorder> record_demos(const std::string& path, const ExperimentSpec& spec,
                                           bool learning_only = false);
// Throws std::runtime_error naming the file when it is not a hebbsim.demos/1 dataset.
std::unique_ptr<DemoFile> open_demos(const std::string& path);

}  // namespace hebbsim
