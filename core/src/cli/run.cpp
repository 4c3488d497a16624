#include <fmt/format.h>

#include <iostream>

#include "cli/common.hpp"
#include "inspect/graph.hpp"
#include "render/video_recorder.hpp"
#include "run_dir.hpp"
#include "runner.hpp"

namespace hebbsim::cli {

Action add_run(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run", "run an experiment: attempts.csv, trajectories.csv, summary.json, ...");
  struct Args : ExperimentArgs {
    std::string out;
    bool quiet = false;
    std::string video, video_attempts = "all";
  };
  auto args = std::make_shared<Args>();
  args->add_to(*cmd);
  cmd->add_option("--out", args->out, "output directory (default: out/EXPERIMENT)");
  cmd->add_flag("--quiet", args->quiet, "no progress lines");
  cmd->add_option("--video", args->video,
                  "write an off-screen rendered video (.mp4 or .avi) of the attempts");
  cmd->add_option("--video-attempts", args->video_attempts,
                  "which attempts the video shows: 'all' (default) or numbers and ranges over the "
                  "run, e.g. 40-43");
  return [args]() {
    auto spec = args->load();
    if (!spec) return kExitBadInput;
    const std::string out = args->out.empty() ? "out/" + spec->name : args->out;
    RunOptions options;
    options.out_dir = out;
    options.progress = !args->quiet;
    std::unique_ptr<VideoRecorder> video;
    if (!args->video.empty()) {
      if (spec->scene.empty())
        throw ConfigError({args->file, 0, 0}, "--video needs an experiment with a scene");
      VideoOptions vo;
      vo.path = args->video;
      try {
        int attempts = 0;
        for (const PhaseSpec& p : spec->phases) attempts += p.attempts;
        vo.attempts = parse_attempt_list(args->video_attempts, attempts);
      } catch (const std::invalid_argument& e) {
        throw ConfigError({"<command line: --video-attempts>", 0, 0}, e.what());
      }
      video = std::make_unique<VideoRecorder>(vo, spec->control_hz);
      options.observers.push_back(video.get());
    }
    // The output directory is taken once every check passed: a bad experiment leaves an
    // earlier run's outputs as they were.
    std::unique_ptr<RunDir> dir;
    options.prepare_output = [&] { dir = std::make_unique<RunDir>(out); };
    RunResult result;
    try {
      Session session(*spec, options);
      write_file_atomically(out + "/config.resolved.yaml", spec->config.to_yaml());
      write_file_atomically(out + "/graph.dot", wiring_dot(*spec, session));
      result = session.run();
      dir->complete();
    } catch (const std::exception& e) {
      if (dir) dir->fail(e.what());
      throw;
    }
    for (const auto& p : result.phases)
      std::cout << fmt::format("{:<20} {:>3}/{:<3} {:6.1f} %\n", p.name, p.successes, p.attempts,
                               p.attempts ? 100.0 * p.successes / p.attempts : 0.0);
    std::cout << fmt::format("simulated {:.1f} s in {:.1f} s ({:.1f}x real time); outputs in {}\n",
                             result.simulated_s, result.wall_s,
                             result.wall_s > 0 ? result.simulated_s / result.wall_s : 0.0, out);
    return 0;
  };
}

}  // namespace hebbsim::cli
