// An experiment file, checked and turned into a plan: which plugins at which rates, which
// phases. Everything a user can get wrong is reported here, before anything runs.
#pragma once

#include <hebbsim/config.hpp>
#include <hebbsim/scheduler.hpp>
#include <optional>
#include <string>
#include <vector>

#include "plugin_loader.hpp"

namespace hebbsim {

struct PluginInstance {
  std::string name;  // the key under plugins:
  PluginType type;
  Params params;
  double rate_hz = 0;
  long long period_ticks = 1;  // physics ticks between two steps
  Location where;
};

struct ExperimentSpec {
  Node config;  // the merged experiment (config.resolved.yaml)
  std::string name;
  std::uint64_t seed = 1;
  std::string scene;  // absolute path, or empty: no world
  double physics_hz = 1000;
  double control_hz = 20;
  double record_hz = 10;
  std::vector<std::string> plugin_paths;
  std::vector<PluginInstance> plugins;  // in phase order: actuators, sensors, tasks, ...
  std::vector<PhaseSpec> phases;
  std::vector<std::string> warnings;  // e.g. a plugin that shadows another of its name
};

struct LoadOptions {
  std::vector<std::string> overrides;     // --set k=v
  std::vector<std::string> plugin_paths;  // --plugin-path
  std::optional<std::uint64_t> seed;      // --seed
};

// Load, merge and check an experiment. Throws ConfigError (or PluginError). Paths in
// spec.config (scene, plugin_paths, Path parameters) are made absolute, so that
// config.resolved.yaml loads again from any directory.
ExperimentSpec load_experiment_spec(const std::string& path, const LoadOptions& options);
// The same from an experiment already merged (`extends:` and `--set` applied), e.g. one a
// command adapted (`hebbsim teach` puts a person in the teacher's place).
ExperimentSpec experiment_spec(Node config, const LoadOptions& options);

// Refuse a key of `map` outside `allowed` (ConfigError at the key: a suggestion, or the
// allowed keys); `where_in` names the map ("the experiment", "a study", ...).
void check_keys(const Node& map, const std::vector<std::string>& allowed,
                const std::string& where_in);

}  // namespace hebbsim
