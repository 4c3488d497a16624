#include "cli/common.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace hebbsim::cli {

void ExperimentArgs::add_to(CLI::App& cmd, bool with_seed, bool required) {
  cmd.add_option("experiment", file, "experiment YAML file")
      ->required(required)
      ->check(CLI::ExistingFile);
  cmd.add_option("--set", sets, "override a key: path.to.key=value (YAML value), repeatable");
  cmd.add_option("--plugin-path", plugin_paths, "directory searched first for plugins, repeatable");
  if (with_seed) cmd.add_option("--seed", seed, "master seed (overrides the experiment's seed:)");
  cmd.add_option("--load-weights", load_weights,
                 "start every network plugin from these weights (.npy)");
}

std::optional<ExperimentSpec> ExperimentArgs::load(
    const std::function<void(Node&, const ExperimentSpec&)>& adapt) const {
  LoadOptions options;
  options.overrides = sets;
  options.plugin_paths = plugin_paths;
  try {
    if (seed) options.seed = Node::scalar(*seed, {"<command line: --seed>", 0, 0}).as_uint64();
    ExperimentSpec spec = load_experiment_spec(file, options);
    if (!load_weights.empty()) {
      // --load-weights is a parameter of every network instance.
      const std::string weights = std::filesystem::absolute(load_weights).string();
      bool any = false;
      for (const auto& p : spec.plugins) {
        if (p.type.kind != Kind::Network) continue;
        options.overrides.push_back("plugins." + p.name + ".params.load_weights=" + weights);
        any = true;
      }
      if (!any) {
        std::cerr << "error: --load-weights given, but the experiment has no network plugin\n";
        return std::nullopt;
      }
      spec = load_experiment_spec(file, options);
    }
    // After the weights, so that what `adapt` adds (teach's person) is in what is returned.
    if (adapt) {
      Node config = spec.config;
      adapt(config, spec);
      spec = experiment_spec(std::move(config), options);
    }
    for (const std::string& w : spec.warnings) std::cerr << "warning: " << w << "\n";
    return spec;
  } catch (const ConfigError& e) {
    std::cerr << e.what() << "\n";
  } catch (const PluginError& e) {
    std::cerr << "error: " << e.what() << "\n";
  }
  return std::nullopt;
}

ScratchDir::ScratchDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "hebbsim.XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw FileError(pattern, "cannot make a scratch directory");
  path_ = pattern;
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

ScratchSession::ScratchSession(const ExperimentSpec& spec, bool blank_images)
    : session_(spec, options(scratch_, blank_images)) {}

RunOptions ScratchSession::options(const ScratchDir& scratch, bool blank_images) {
  RunOptions o;
  o.out_dir = scratch.path();
  o.progress = false;
  o.blank_images = blank_images;
  return o;
}

std::string output_dir(const std::string& out, const ExperimentSpec& spec) {
  return out.empty() ? "out/" + spec.name : out;
}

RunResult run_and_print(const ExperimentSpec& spec, RunOptions options, RunDir& dir,
                        const std::vector<std::function<void()>>& finish) {
  const RunResult result = run_in_directory(spec, std::move(options), dir, finish);
  for (const auto& p : result.phases)
    std::cout << fmt::format("{:<20} {:>3}/{:<3} {:6.1f} %\n", p.name, p.successes, p.attempts,
                             p.attempts ? 100.0 * p.successes / p.attempts : 0.0);
  if (!result.stopped_early.empty()) std::cout << "stopped early: " << result.stopped_early << "\n";
  std::cout << fmt::format(
      "simulated {:.1f} s in {:.1f} s ({:.1f}x real time); outputs in {}\n", result.simulated_s,
      result.wall_s, result.wall_s > 0 ? result.simulated_s / result.wall_s : 0.0, dir.path());
  return result;
}

}  // namespace hebbsim::cli
