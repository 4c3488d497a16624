// hebbsim: run, validate and inspect experiments. See `hebbsim --help`.
#include <hebbsim/config.hpp>
#include <hebbsim/files.hpp>
#include <iostream>
#include <vector>

#include "cli/commands.hpp"
#include "interrupt.hpp"
#include "plugin_loader.hpp"
#include "text.hpp"

int main(int argc, char** argv) {
  hebbsim::escape_terminal_output();  // names and labels never reach the terminal raw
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
  add(hebbsim::cli::add_reach);
  add(hebbsim::cli::add_compare);
  // A command that is not one: named, with the ones there are.
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const auto& [sub, action] : commands) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      const std::string near = hebbsim::closest_match(argv[1], names);
      std::cerr << "error: unknown command '" << argv[1] << "'"
                << (near.empty() ? "" : "; did you mean '" + near + "'?")
                << "\nthe commands are: " << list << " (hebbsim --help)\n";
      return hebbsim::cli::kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : hebbsim::cli::kExitBadInput;
  }
  // Bad input is exit 2 with the message, a signal 128 + N; anything else that stops a
  // command is exit 1.
  try {
    for (auto& [sub, action] : commands)
      if (sub->parsed()) {
        const int code = action();
        hebbsim::throw_if_interrupted();  // a command that finished anyway was still cut short
        return code;
      }
  } catch (const hebbsim::Interrupted& e) {
    std::cerr << "hebbsim: " << e.what() << ": the outputs are marked interrupted, not complete\n";
    return 128 + e.signal();
  } catch (const hebbsim::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return hebbsim::cli::kExitBadInput;
  } catch (const hebbsim::PluginError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return hebbsim::cli::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return hebbsim::interrupted() ? 128 + hebbsim::interrupt_signal() : hebbsim::cli::kExitFailure;
  }
  return hebbsim::cli::kExitBadInput;
}
