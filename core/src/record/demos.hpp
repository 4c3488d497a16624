// Demonstrations as a dataset: every attempt of a run, sample by sample at the control rate,
// as the networks read the bus (every signal: sensors, task labels, the teacher's and the
// arm's commands, who acts), with its outcome — in HDF5, in robomimic's conventions
// (docs/teaching.md, "Demonstrations as a dataset"):
//
//   /data                       attrs: format ("hebbsim.demos/2"), total (samples over all
//                               demos), num_demos, env_args (JSON: env_name, type 2,
//                               env_kwargs {config: the resolved experiment, seed}: what
//                               hebbsim.Env(**env_kwargs) is built from),
//                               hebbsim_fingerprint, hebbsim_fingerprint_parts (fingerprint.hpp)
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
// experiment's networks from it (DemoFile) and runs its other phases.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "record/fingerprint.hpp"
#include "runner.hpp"

namespace hebbsim {

// In libhebbsim_demos (HDF5 and what it pulls in), loaded on first use (module.hpp): a
// process that records or reads nothing does not load HDF5.
class DemoRecorder : public RunObserver {
 public:
  virtual int demos() const = 0;  // demonstrations written so far
  virtual void finish() = 0;      // the run completed: the dataset is put in place
};

// Written at path's staging name (files.hpp) from the first demonstration on, put in place by
// finish(). `spec` is the resolved experiment, kept in env_args; `fingerprint` is what made
// the demonstrations (for `hebbsim teach`, the experiment the person stands in for).
// `learning_only`: only the attempts of phases that learn, all that a replay reads.
std::unique_ptr<DemoRecorder> record_demos(const std::string& path, const ExperimentSpec& spec,
                                           const Fingerprint& fingerprint,
                                           bool learning_only = false);

// A dataset read back and checked whole: its demonstrations by phase, in recorded order.
class DemoFile : public ReplaySource {
 public:
  const std::vector<ReplayDemo>* demos(const std::string& phase) const override;
  std::string path;
  int total = 0;
  std::map<std::string, std::vector<ReplayDemo>> by_phase;
  std::optional<Fingerprint> fingerprint;  // none: written by another tool
};

// Reads `path` through the door (files.hpp) in a child process with memory and time limits
// (libhdf5 is not safe on crafted files: a crash or a hang there is this error, not
// hebbsim's), and checks every value replay reads. Throws ConfigError naming the file and
// the place (a dataset path) when it is not a dataset replay can learn from.
DemoFile open_demos(const std::string& path);
// What open_demos does with what its child sent back (record/demo_stream.hpp): decoded within
// `budget` bytes of values, then checked. For the fuzzer of that side alone.
DemoFile demos_from_stream(const std::string& path, const std::string& stream,
                           std::uint64_t budget);

// Refuses (ConfigError) a dataset `spec` cannot learn from: another experiment's (by the
// fingerprint, naming the parts that differ) unless `any_experiment`, and one that does not
// hold every learning phase of `spec` whole, attempt by attempt, on its control ticks.
void check_demos_for(const DemoFile& demos, const ExperimentSpec& spec, bool any_experiment);

}  // namespace hebbsim
