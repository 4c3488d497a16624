// hebbsim: run, validate and inspect experiments. See `hebbsim --help`.
#include <hebbsim/config.hpp>
#include <iostream>
#include <vector>

#include "cli/commands.hpp"
#include "plugin_loader.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hebbsim: predictive Hebbian learning on a simulated iCub, declared in YAML"};
  app.set_version_flag("--version", std::string("hebbsim ") + HEBBSIM_VERSION);
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, hebbsim::cli::Action>> commands;
  auto add = [&](hebbsim::cli::Action (*adder)(CLI::App&)) {
    size_t before = app.get_subcommands({}).size();
    hebbsim::cli::Action action = adder(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(action));
  };
  add(hebbsim::cli::add_run);
  add(hebbsim::cli::add_teach);
  add(hebbsim::cli::add_replay);
  add(hebbsim::cli::add_validate);
  add(hebbsim::cli::add_describe);
  add(hebbsim::cli::add_plugins);
  add(hebbsim::cli::add_bench);
  add(hebbsim::cli::add_sweep);
  add(hebbsim::cli::add_report);
  add(hebbsim::cli::add_render);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : hebbsim::cli::kExitBadInput;
  }
  // Bad input is exit 2 with the message; anything else that stops a command is exit 1.
  try {
    for (auto& [sub, action] : commands)
      if (sub->parsed()) return action();
  } catch (const hebbsim::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return hebbsim::cli::kExitBadInput;
  } catch (const hebbsim::PluginError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return hebbsim::cli::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return hebbsim::cli::kExitFailure;
  }
  return hebbsim::cli::kExitBadInput;
}
