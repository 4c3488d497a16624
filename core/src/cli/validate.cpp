#include <filesystem>
#include <iostream>

#include "cli/common.hpp"
#include "inspect/graph.hpp"
#include "runner.hpp"

namespace hebbsim::cli {

Action add_validate(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate",
                                 "check an experiment without running it (exit 0 valid, 2 not)");
  struct Args : ExperimentArgs {
    std::string graph;
  };
  auto args = std::make_shared<Args>();
  args->add_to(*cmd);
  cmd->add_option(
      "--graph", args->graph,
      "also draw the data flow (plugins, signals, phases, rates) as .dot, .svg or .png");
  return [args]() {
    auto spec = args->load();
    if (!spec) return kExitBadInput;
    // Setting up runs the scene's and every plugin's own checks; nothing is written.
    try {
      ScratchSession session(*spec, /*blank_images=*/true);
      if (!args->graph.empty()) write_graph(args->graph, wiring_dot(*spec, *session));
    } catch (const ConfigError& e) {
      std::cerr << e.what() << "\n";
      return kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return kExitBadInput;
    }
    std::cout << args->file << ": valid (" << spec->plugins.size() << " plugins, "
              << spec->phases.size() << " phases)\n";
    return 0;
  };
}

}  // namespace hebbsim::cli
