#include <filesystem>
#include <iostream>

#include "cli/common.hpp"
#include "runner.hpp"

namespace hebbsim::cli {

Action add_validate(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate",
                                 "check an experiment without running it (exit 0 valid, 2 not)");
  auto args = std::make_shared<ExperimentArgs>();
  args->add_to(*cmd);
  return [args]() {
    auto spec = args->load();
    if (!spec) return kExitBadInput;
    // Setting up runs the scene's and every plugin's own checks; nothing is written.
    try {
      RunOptions options;
      options.out_dir = std::filesystem::temp_directory_path().string();
      options.progress = false;
      Session session(*spec, options);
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
