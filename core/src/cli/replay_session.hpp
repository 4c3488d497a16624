// `hebbsim replay device_trace.csv`: a teach session run again from the trace alone, the
// experiment, --joints and where the person ended it read from the trace's header
// (teach/session_trace.hpp), the input from its rows; no window.
#pragma once

#include <string>

#include "cli/common.hpp"

namespace hebbsim::cli {

// Refuses (ConfigError at --out) an input inside `dir`, which the run replaces.
void refuse_input_inside(const RunDir& dir, const std::string& input);

// A device trace, not a dataset: by its name (.csv).
bool is_device_trace(const std::string& path);

// Runs the session of `trace` into `out` (default out/EXPERIMENT). What the command line adds
// (EXPERIMENT, --set, --seed) must leave the recorded experiment as it is: otherwise a
// ConfigError at the trace's line that would change. Returns the exit code.
int replay_session(const std::string& trace, const ExperimentArgs& args, const std::string& out,
                   bool quiet);

}  // namespace hebbsim::cli
