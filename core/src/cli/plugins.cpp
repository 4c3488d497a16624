#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "plugin_loader.hpp"

namespace hebbsim::cli {

Action add_plugins(CLI::App& app) {
  auto* cmd = app.add_subcommand("plugins",
                                 "list every plugin found on the search path, with its parameters");
  struct Args {
    std::vector<std::string> paths;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--plugin-path", args->paths, "directory searched first, repeatable");
  cmd->add_flag("--json", args->json, "print a JSON array");
  cmd->footer("Exit status 2 when a library on the search path was refused (listed with why).");
  return [args]() {
    PluginLoader loader(args->paths, {});
    const PluginLoader::Scan& scan = loader.scan();
    if (args->json) {
      nlohmann::ordered_json out = nlohmann::ordered_json::array();
      for (const auto& p : scan.found) {
        nlohmann::ordered_json params = nlohmann::ordered_json::array();
        for (const auto& s : p.parameters)
          params.push_back({{"name", s.name},
                            {"type", to_string(s.type)},
                            {"default", s.required() ? nlohmann::ordered_json()
                                                     : nlohmann::ordered_json(s.default_yaml)},
                            {"required", s.required()},
                            {"doc", s.doc}});
        out.push_back({{"kind", to_string(p.kind)},
                       {"name", p.name},
                       {"library", p.path},
                       {"api_version", p.api_version},
                       {"description", p.description},
                       {"parameters", params}});
      }
      std::cout << out.dump(2) << "\n";
    } else {
      std::cout << "search path:\n";
      for (const auto& d : loader.search_path()) std::cout << "  " << d << "\n";
      for (const auto& p : scan.found) {
        std::cout << "\n"
                  << to_string(p.kind) << " " << p.name << "  (API " << p.api_version << ", "
                  << p.path << ")\n  " << p.description << "\n";
        for (const auto& s : p.parameters)
          std::cout << "    " << s.name << " (" << to_string(s.type) << ", "
                    << (s.required() ? "required" : "default " + s.default_yaml) << "): " << s.doc
                    << "\n";
      }
    }
    for (const auto& r : scan.refused) std::cerr << "refused: " << r << "\n";
    for (const auto& s : scan.shadowed) std::cerr << "shadowed: " << s << "\n";
    // A library on the path that cannot be used is a fault of the installation.
    return scan.refused.empty() ? 0 : kExitBadInput;
  };
}

}  // namespace hebbsim::cli
