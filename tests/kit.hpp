// The test kit (hebbsim/testing.hpp) with the bundled plugins of this build, by name.
#pragma once

#include <hebbsim/testing.hpp>
#include <map>
#include <string>

#include "plugin_loader.hpp"

namespace hebbsim::testing {

// Libraries stay loaded for the whole test program: an exception thrown in a plugin
// (a ConfigError from configure) may run code of that library after the plugin is gone.
inline const PluginType& library(const std::string& name) {
  static std::map<std::string, PluginType> loaded;
  auto it = loaded.find(name);
  if (it == loaded.end())
    it = loaded.emplace(name, PluginLoader({HEBBSIM_BINARY_DIR "/plugins"}, {}).find(name)).first;
  return it->second;
}

// `plugin` as instance `instance` of `run`, its parameters from YAML text (errors located in
// "INSTANCE.yaml"), as an experiment file would give them.
inline Plugin& add_plugin(TestRun& run, const std::string& plugin, const std::string& instance,
                          const std::string& params_yaml = "{}", double rate_hz = 0) {
  const PluginType& lib = library(plugin);
  return run.add(instance, lib.kind, lib.create(),
                 Params(lib.parameters, parse_yaml_string(params_yaml, instance + ".yaml"),
                        "plugin instance '" + instance + "' (" + plugin + ")"),
                 rate_hz, plugin);
}

// A phase of the protocol, for TestRun::set_phases.
inline PhaseSpec phase(const std::string& name, double takeover_s = -1, bool learn = false,
                       double time_limit_s = 30) {
  PhaseSpec p;
  p.name = name;
  p.takeover_s = takeover_s;
  p.learn = learn;
  p.time_limit_s = time_limit_s;
  return p;
}

}  // namespace hebbsim::testing
