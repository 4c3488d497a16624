// Demonstrations as a dataset: every attempt of a run, sample by sample at the control rate,
// as the networks read the bus (every signal: sensors, task labels, the teacher's and the
// arm's commands, who acts), with its outcome — in HDF5, in robomimic's conventions
// (docs/teaching.md, "Demonstrations as a dataset"):
//
//   /data                       attrs: format ("hebbsim.demos/2"), total (samples over all
//                               demos), num_demos, env_args (JSON: env_name, type 2,
//                               env_kwargs {config: the resolved experiment, seed}: what
//                               hebbsim.Env(**env_kwargs) is built from)
//   /data/demo_N                attrs: num_samples, number, phase, index, learn, hypothesis,
//                               takeover_s, time_limit_s, tasks (JSON), success, reason,
//                               robot_from_s, stopped_at_s
//   /data/demo_N/time           (T) seconds into the attempt
//   /data/demo_N/obs/SIGNAL     (T x channels) float64; attr channels (JSON: name, min, max,
//                               neurons, unit)
//   /data/demo_N/next_obs/SIGNAL  obs one sample on (the last sample repeated)
//   /data/demo_N/actions        (T x joints) what the arm executed (arm.command), deg/s
//   /data/demo_N/actions_teacher  (T x joints) the teacher's command, deg/s
//   /data/demo_N/states         (T x D) record/world_state.hpp; attr names
//   /data/demo_N/learned        (T) 1 where a network learned from the sample
//   /data/demo_N/rewards        (T) 1 at the last sample of a successful attempt
//   /data/demo_N/dones          (T) 1 at the last sample
//   /mask/train, /mask/valid    the learning phases' demos, every tenth in valid
//   /mask/learned               the demos a network learned from (successful, teacher-acted)
//
// No object carries a modification time: the same run writes the same bytes.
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
// Throws std::runtime_error naming the file when it is not a hebbsim.demos/2 dataset.
std::unique_ptr<DemoFile> open_demos(const std::string& path);

}  // namespace hebbsim
