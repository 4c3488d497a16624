#include <algorithm>
#include <filesystem>
#include <iostream>

#include "cli/common.hpp"
#include "interrupt.hpp"
#include "record/demos.hpp"

namespace hebbsim::cli {

Action add_replay(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "replay",
      "train an experiment's networks from recorded demonstrations (hebbsim run/teach "
      "--record), then run its other phases: one dataset, many network variants");
  struct Args : ExperimentArgs {
    std::string demos, out;
    bool quiet = false, any_experiment = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("demos", args->demos, "the dataset (.h5)")->required();
  args->add_to(*cmd);
  cmd->add_option("--out", args->out, "output directory (default: out/EXPERIMENT)");
  cmd->add_flag("--quiet", args->quiet, "no progress lines");
  cmd->add_flag("--any-experiment", args->any_experiment,
                "learn from a dataset another experiment recorded (its fingerprint differs), or "
                "one without a fingerprint (written by another tool)");
  return [args]() {
    catch_interrupts();
    auto spec = args->load();
    if (!spec) return kExitBadInput;
    // Every check runs before anything is written: the dataset is read and checked whole.
    RunDir dir(output_dir(args->out, *spec));
    // The run replaces its directory when it completes: it must not hold the dataset.
    const auto dataset = std::filesystem::weakly_canonical(args->demos);
    const auto out = std::filesystem::weakly_canonical(dir.path());
    if (std::mismatch(out.begin(), out.end(), dataset.begin(), dataset.end()).first == out.end())
      throw ConfigError({"<command line: --out>", 0, 0},
                        "the dataset " + args->demos + " is inside the output directory " +
                            dir.path() + ", which the run replaces: give --out another one");
    const DemoFile demos = open_demos(args->demos);
    check_demos_for(demos, *spec, args->any_experiment);
    RunOptions options;
    options.progress = !args->quiet;
    options.replay = &demos;
    run_and_print(*spec, options, dir);
    return 0;
  };
}

}  // namespace hebbsim::cli
