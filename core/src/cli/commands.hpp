// The subcommands of `hebbsim`; each adds itself to the CLI11 app and runs when chosen.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace hebbsim::cli {

// Exit codes: 0 fine, 1 a run failed, 2 bad input (config, plugin, arguments).
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

using Action = std::function<int()>;

Action add_run(CLI::App& app);
Action add_validate(CLI::App& app);
Action add_plugins(CLI::App& app);
Action add_bench(CLI::App& app);
Action add_sweep(CLI::App& app);
Action add_report(CLI::App& app);
Action add_render(CLI::App& app);
Action add_describe(CLI::App& app);
Action add_replay(CLI::App& app);
Action add_teach(CLI::App& app);

}  // namespace hebbsim::cli
