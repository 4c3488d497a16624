// A robot driven from outside the run (hebbsim.Env, `hebbsim bench python`): the experiment's
// networks give way to one network plugin made by the host, which publishes the command and
// the stop signal the arbiter reads (network.command with the teacher's channels, deg/s;
// network.stop) as the host last set them. Everything else runs as in `hebbsim run`.
#pragma once

#include <memory>
#include <vector>

#include "experiment.hpp"

namespace hebbsim {

struct ExternalCommand {
  std::vector<double> command;  // one per channel of teacher.command; empty: still
  bool stop = false;
};

// `spec` with every network instance replaced by the plugin "policy" (kind network, at
// control_hz) that publishes `source`.
ExperimentSpec with_external_policy(ExperimentSpec spec, std::shared_ptr<ExternalCommand> source);

}  // namespace hebbsim
