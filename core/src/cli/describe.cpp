#include "inspect/describe.hpp"

#include <filesystem>
#include <iostream>

#include "cli/common.hpp"
#include "runner.hpp"

namespace hebbsim::cli {

Action add_describe(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "describe",
      "what a plugin author needs to know of an experiment: plugins, joints, objects, cameras, "
      "every signal with its publisher, readers and channels");
  struct Args : ExperimentArgs {
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  args->add_to(*cmd);
  cmd->add_flag("--json", args->json, "print JSON");
  return [args]() {
    auto spec = args->load();
    if (!spec) return kExitBadInput;
    ScratchSession session(*spec, /*blank_images=*/true);  // what it lists needs no picture
    const auto d = describe(*spec, *session);
    std::cout << (args->json ? d.dump(2) + "\n" : describe_text(d));
    return 0;
  };
}

}  // namespace hebbsim::cli
