#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "cli/common.hpp"
#include "runner.hpp"

namespace fs = std::filesystem;

namespace hebbsim::cli {

Action add_run(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run", "run an experiment: attempts.csv, trajectories.csv, summary.json, ...");
  struct Args : ExperimentArgs {
    std::string out;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  args->add_to(*cmd);
  cmd->add_option("--out", args->out, "output directory (default: out/EXPERIMENT)");
  cmd->add_flag("--quiet", args->quiet, "no progress lines");
  return [args]() {
    auto spec = args->load();
    if (!spec) return kExitBadInput;
    const std::string out = args->out.empty() ? "out/" + spec->name : args->out;
    try {
      fs::create_directories(out);
      RunOptions options;
      options.out_dir = out;
      options.progress = !args->quiet;
      Session session(*spec, options);  // every check passed: now outputs may be written
      write_file_atomically(out + "/config.resolved.yaml", spec->config.to_yaml());
      RunResult result = session.run();
      for (const auto& p : result.phases)
        std::cout << fmt::format("{:<20} {:>3}/{:<3} {:6.1f} %\n", p.name, p.successes, p.attempts,
                                 p.attempts ? 100.0 * p.successes / p.attempts : 0.0);
      std::cout << fmt::format(
          "simulated {:.1f} s in {:.1f} s ({:.1f}x real time); outputs in {}\n", result.simulated_s,
          result.wall_s, result.wall_s > 0 ? result.simulated_s / result.wall_s : 0.0, out);
    } catch (const ConfigError& e) {
      std::cerr << e.what() << "\n";
      return kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return kExitFailure;
    }
    return 0;
  };
}

}  // namespace hebbsim::cli
