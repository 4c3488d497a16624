#include <fmt/format.h>

#include <iostream>

#include "cli/common.hpp"
#include "interrupt.hpp"
#include "record/demos.hpp"
#include "render/video_recorder.hpp"
#include "runner.hpp"

namespace hebbsim::cli {

Action add_run(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run", "run an experiment: attempts.csv, trajectories.csv, summary.json, ...");
  struct Args : ExperimentArgs {
    std::string out;
    bool quiet = false, record_learning = false;
    std::string video, video_attempts = "all", record;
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
  auto* record = cmd->add_option(
      "--record", args->record,
      "record every attempt as a demonstration dataset (HDF5, robomimic layout): what "
      "`hebbsim replay` trains from");
  cmd->add_flag("--record-learning", args->record_learning,
                "with --record: only the attempts of phases that learn (all that replay reads)")
      ->needs(record);
  return [args]() {
    catch_interrupts();
    auto spec = args->load();
    if (!spec) return kExitBadInput;
    // Every path is checked now, before anything is written.
    RunDir dir(output_dir(args->out, *spec));
    RunOptions options;
    options.progress = !args->quiet;
    std::unique_ptr<VideoRecorder> video;
    if (!args->video.empty()) {
      if (spec->scene.empty())
        throw ConfigError({args->file, 0, 0}, "--video needs an experiment with a scene");
      VideoOptions vo;
      vo.path = dir.place(args->video, "--video");
      check_video_path(vo.path);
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
    std::unique_ptr<DemoRecorder> demos;
    if (!args->record.empty()) {
      demos = record_demos(dir.place(args->record, "--record"), *spec,
                           demonstration_fingerprint(*spec), args->record_learning);
      options.observers.push_back(demos.get());
    }
    run_and_print(*spec, options, dir,
                  {[&] {
                     if (video) video->finish();
                   },
                   [&] {
                     if (demos) demos->finish();
                   }});
    return 0;
  };
}

}  // namespace hebbsim::cli
