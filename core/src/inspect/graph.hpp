// The data flow of an experiment as Graphviz DOT: plugins grouped by the phase they run in
// (with their plugin, rate and kind), the signals between them, the protocol's shared task
// signals, and the world that actuators command and the others look at.
#pragma once

#include <string>

#include "runner.hpp"

namespace hebbsim {

std::string wiring_dot(const ExperimentSpec& spec, const Session& session);

// Writes `dot` to `path`: as it is for .dot, drawn by Graphviz's dot for .svg and .png.
// Throws std::runtime_error when dot is missing or fails.
void write_graph(const std::string& path, const std::string& dot);

}  // namespace hebbsim
