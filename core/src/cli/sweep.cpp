#include "sweep.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/commands.hpp"

namespace hebbsim::cli {

Action add_sweep(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep",
                                 "run every study of a sweep file over N seeds in parallel, "
                                 "resumably; write results.csv and table.md");
  struct Args {
    std::string file, out;
    int seeds = 0, jobs = 1;
    std::vector<std::string> plugin_paths;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("sweep", args->file, "sweep YAML file (e.g. configs/paper.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "output directory; re-running with the same one resumes")
      ->required();
  cmd->add_option("--seeds", args->seeds, "seeds per study (default: the sweep file's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--jobs,-j", args->jobs, "runs in parallel (processes)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--plugin-path", args->plugin_paths,
                  "directory searched first for plugins, repeatable");
  cmd->add_flag("--quiet", args->quiet, "no progress lines");
  return [args]() {
    SweepSpec spec = load_sweep(args->file);
    SweepOptions options;
    options.out_dir = args->out;
    options.seeds = args->seeds;
    options.jobs = args->jobs;
    options.plugin_paths = args->plugin_paths;
    options.progress = !args->quiet;
    options.hebbsim_exe = std::filesystem::read_symlink("/proc/self/exe").string();
    int failed = run_sweep(spec, options);
    std::cout << std::ifstream(args->out + "/table.md").rdbuf();
    if (failed) {
      std::cerr << failed << " runs failed; see their log.txt under " << args->out << "/runs\n";
      return kExitFailure;
    }
    return 0;
  };
}

}  // namespace hebbsim::cli
