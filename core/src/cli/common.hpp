// What several subcommands share: the options that pick an experiment, and loading it
// with errors printed the way editors jump to them (FILE:LINE:COL: error: ...).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "experiment.hpp"

namespace hebbsim::cli {

struct ExperimentArgs {
  std::string file;
  std::vector<std::string> sets;
  std::vector<std::string> plugin_paths;
  std::optional<std::string> seed;  // parsed as a 64-bit unsigned number, like seed:
  std::string load_weights;

  void add_to(CLI::App& cmd, bool with_seed = true);
  // Load and check; prints the error and returns nullopt on bad input.
  std::optional<ExperimentSpec> load() const;
};

}  // namespace hebbsim::cli
