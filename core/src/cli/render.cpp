#include <filesystem>
#include <iostream>

#include "cli/common.hpp"
#include "render/video.hpp"
#include "runner.hpp"

namespace hebbsim::cli {

Action add_render(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "render", "write one off-screen rendered frame of an experiment's scene (PNG)");
  struct Args : ExperimentArgs {
    std::string camera = "overview", out;
    int attempt = 0;
  };
  auto args = std::make_shared<Args>();
  args->add_to(*cmd);
  cmd->add_option("--camera", args->camera, "a camera of the scene (e.g. left_eye, overview)");
  cmd->add_option("--out", args->out, "the image file (.png)")->required();
  cmd->add_option("--attempt", args->attempt,
                  "draw the objects as attempt N of the first phase places them (N from 0)")
      ->check(whole_number(0, 10000000));
  return [args]() {
    auto spec = args->load();
    if (!spec) return kExitBadInput;
    if (spec->scene.empty())
      throw ConfigError({args->file, 0, 0}, "the experiment has no scene to render");
    // Placing attempt N runs every attempt before it: only attempts the phase has.
    if (spec->phases.empty() || args->attempt >= spec->phases[0].attempts)
      throw ConfigError({"<command line: --attempt>", 0, 0},
                        "--attempt " + std::to_string(args->attempt) + ": the first phase has " +
                            std::to_string(spec->phases.empty() ? 0 : spec->phases[0].attempts) +
                            " attempts");
    ScratchSession session(*spec, /*blank_images=*/false);
    session->preview(args->attempt);
    write_image(args->out, session->world()->render(args->camera));
    std::cout << "wrote " << args->out << "\n";
    return 0;
  };
}

}  // namespace hebbsim::cli
