// The subcommands of `hebbsim`; each adds itself to the CLI11 app and runs when chosen.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace hebbsim::cli {

// Exit codes: 0 fine, 1 a run failed, 2 bad input (config, plugin, arguments).
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

using Action = std::function<int()>;

// A whole number in [lo, hi], with a message that says so (CLI11's own prints the range of
// a double).
inline CLI::Validator whole_number(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        std::size_t used = 0;
        long long v = 0;
        try {
          v = std::stoll(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != text.size() || v < lo || v > hi)
          return "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                 ", not '" + text + "'";
        return "";
      },
      "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

Action add_run(CLI::App& app);
Action add_validate(CLI::App& app);
Action add_plugins(CLI::App& app);
Action add_bench(CLI::App& app);
Action add_sweep(CLI::App& app);
Action add_report(CLI::App& app);
Action add_render(CLI::App& app);
Action add_reach(CLI::App& app);
Action add_compare(CLI::App& app);
Action add_describe(CLI::App& app);
Action add_replay(CLI::App& app);
Action add_teach(CLI::App& app);

}  // namespace hebbsim::cli
