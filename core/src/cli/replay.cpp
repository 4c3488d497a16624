#include <algorithm>
#include <filesystem>
#include <iostream>

#include "cli/common.hpp"
#include "record/demos.hpp"

namespace hebbsim::cli {

Action add_replay(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "replay",
      "train an experiment's networks from recorded demonstrations (hebbsim run/teach "
      "--record), then run its other phases: one dataset, many network variants");
  struct Args : ExperimentArgs {
    std::string demos, out;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("demos", args->demos, "the dataset (.h5)")->required()->check(CLI::ExistingFile);
  args->add_to(*cmd);
  cmd->add_option("--out", args->out, "output directory (default: out/EXPERIMENT)");
  cmd->add_flag("--quiet", args->quiet, "no progress lines");
  return [args]() {
    auto spec = args->load();
    if (!spec) return kExitBadInput;
    RunOptions options;
    options.out_dir = output_dir(args->out, *spec);
    // The run directory is emptied before the run: it must not hold the dataset.
    const auto dataset = std::filesystem::weakly_canonical(args->demos);
    const auto out = std::filesystem::weakly_canonical(options.out_dir);
    if (std::mismatch(out.begin(), out.end(), dataset.begin(), dataset.end()).first == out.end())
      throw ConfigError({"<command line: --out>", 0, 0},
                        "the dataset " + args->demos + " is inside the output directory " +
                            options.out_dir + ", which the run replaces: give --out another one");
    const std::unique_ptr<DemoFile> demos = open_demos(args->demos);
    options.progress = !args->quiet;
    options.replay = demos.get();
    run_and_print(*spec, options);
    return 0;
  };
}

}  // namespace hebbsim::cli
