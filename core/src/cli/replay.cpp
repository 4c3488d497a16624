#include <iostream>

#include "cli/common.hpp"
#include "cli/replay_session.hpp"
#include "interrupt.hpp"
#include "record/demos.hpp"

namespace hebbsim::cli {

Action add_replay(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "replay",
      "train an experiment's networks from recorded demonstrations (hebbsim run/teach "
      "--record), then run its other phases: one dataset, many network variants; or run a "
      "teach session again from its device_trace.csv, which needs nothing else");
  struct Args : ExperimentArgs {
    std::string demos, out;
    bool quiet = false, any_experiment = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("demos", args->demos,
                  "the dataset (.h5), or a teach session's device trace (.csv)")
      ->required();
  args->add_to(*cmd, true, false);
  cmd->add_option("--out", args->out, "output directory (default: out/EXPERIMENT)");
  cmd->add_flag("--quiet", args->quiet, "no progress lines");
  cmd->add_flag("--any-experiment", args->any_experiment,
                "learn from a dataset another experiment recorded (its fingerprint differs), or "
                "one without a fingerprint (written by another tool)");
  return [args]() {
    catch_interrupts();
    if (is_device_trace(args->demos)) {
      if (args->any_experiment)
        throw ConfigError({"<command line: --any-experiment>", 0, 0},
                          "--any-experiment is for a dataset (.h5): a device trace replays the "
                          "session that recorded it");
      return replay_session(args->demos, *args, args->out, args->quiet);
    }
    if (args->file.empty())
      throw ConfigError(
          {"<command line>", 0, 0},
          "replay " + args->demos + " needs the EXPERIMENT whose networks learn from it");
    auto spec = args->load();
    if (!spec) return kExitBadInput;
    // Every check runs before anything is written: the dataset is read and checked whole.
    RunDir dir(output_dir(args->out, *spec));
    refuse_input_inside(dir, args->demos);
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
