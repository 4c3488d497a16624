#include "bench/bench.hpp"

#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"

namespace hebbsim::cli {

Action add_bench(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "run the built-in benchmarks (all, or those named)");
  struct Args {
    std::vector<std::string> names;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  std::string help = "benchmarks to run:";
  for (const auto& b : builtin_benchmarks()) help += "\n  " + b.name + ": " + b.doc;
  cmd->add_option("names", args->names, help);
  cmd->add_flag("--json", args->json, "print one JSON object of figures");
  return [args]() {
    std::vector<Benchmark> all = builtin_benchmarks();
    std::vector<Benchmark> chosen;
    for (const auto& n : args->names) {
      auto it =
          std::find_if(all.begin(), all.end(), [&](const Benchmark& b) { return b.name == n; });
      if (it == all.end()) {
        std::cerr << "error: no benchmark '" << n << "' (there are:";
        for (const auto& b : all) std::cerr << " " << b.name;
        std::cerr << ")\n";
        return kExitBadInput;
      }
      chosen.push_back(*it);
    }
    if (chosen.empty()) chosen = all;
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (const auto& b : chosen) {
      if (!args->json) std::cerr << "running " << b.name << " ...\n";
      for (const auto& [k, v] : b.run()) {
        out[k] = v;
        if (!args->json) std::cout << fmt::format("{:<40} {:>14.1f}\n", k, v);
      }
    }
    if (args->json) std::cout << out.dump(2) << "\n";
    return 0;
  };
}

}  // namespace hebbsim::cli
