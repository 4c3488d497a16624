#include "experiment.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <hebbsim/files.hpp>

namespace hebbsim {

void check_keys(const Node& map, const std::vector<std::string>& allowed,
                const std::string& where_in) {
  if (!map.is_map()) throw ConfigError(map.where(), where_in + " must be a map");
  for (const auto& [key, value] : map.entries()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string msg = "unknown key '" + key + "' in " + where_in;
    std::string near = closest_match(key, allowed);
    if (!near.empty())
      msg += "; did you mean '" + near + "'?";
    else {
      msg += " (allowed:";
      for (const auto& a : allowed) msg += " " + a;
      msg += ")";
    }
    throw ConfigError(map.key_where(key), msg);
  }
}

namespace {

// The largest rate and duration: ticks (rate x duration) stay far inside 64 bits.
constexpr double kMaxHz = 1e6, kMaxSeconds = 1e6;
constexpr long long kMaxAttempts = 10000000;

double positive(const Node& n, const std::string& what, double max) {
  double v = n.as_double();
  if (!(v > 0) || !(v <= max))
    throw ConfigError(n.where(), what + " must be a positive number, at most " +
                                     fmt::format("{:g}", max) + ", not " + n.text());
  return v;
}

// A name that becomes part of a file or directory name.
std::string safe_name(const std::string& name, const Location& where, const std::string& what) {
  if (!is_safe_name(name))
    throw ConfigError(where, what + " '" + name + "' is not a safe file name (" + kSafeNameRule +
                                 "): it names files in the output directory");
  return name;
}

// `seconds` as a whole number of periods of `hz`; refuses what would be rounded.
void whole_periods(const Node& n, double seconds, double hz, const std::string& what) {
  const double periods = seconds * hz;
  if (std::abs(periods - std::round(periods)) > 1e-9 * std::max(1.0, periods))
    throw ConfigError(n.where(), fmt::format("{} {} s is not a whole number of periods of {} Hz "
                                             "({} s): it would be rounded",
                                             what, n.text(), hz, 1 / hz));
}

// Ticks between two steps at `rate_hz`; the rate must divide the physics rate exactly.
long long period_of(double rate_hz, double physics_hz, const Node& at, const std::string& what) {
  double ratio = physics_hz / rate_hz;
  long long ticks = std::llround(ratio);
  if (ticks < 1 || std::abs(ratio - static_cast<double>(ticks)) > 1e-9 * ratio)
    throw ConfigError(
        at.where(),
        fmt::format("{} {} Hz does not divide the physics rate {} Hz (physics_hz / rate "
                    "must be a whole number)",
                    what, at.text(), physics_hz));
  return ticks;
}

// A phase's `variants: {TASK: [names]}`: each TASK one the phase runs, each list non-empty
// and without repeats. Whether the task offers the names is checked once it is configured.
std::vector<PhaseSpec::Variants> phase_variants(const Node& v, const std::string& phase,
                                                const std::vector<std::string>& tasks) {
  if (!v.is_map())
    throw ConfigError(v.where(),
                      "variants must be a map of task instance to a list of variant "
                      "names, e.g. {pushing: [left]}");
  std::vector<PhaseSpec::Variants> out;
  for (const auto& [task, list] : v.entries()) {
    if (std::find(tasks.begin(), tasks.end(), task) == tasks.end()) {
      std::string msg = "phase '" + phase + "' chooses variants of '" + task +
                        "', which is no task this phase runs";
      std::string near = closest_match(task, tasks);
      if (!near.empty()) msg += "; did you mean '" + near + "'?";
      throw ConfigError(v.key_where(task), msg);
    }
    if (!list.is_sequence() || list.items().empty())
      throw ConfigError(list.where(),
                        "variants of '" + task + "' must be a non-empty list of names");
    PhaseSpec::Variants choice{task, v.key_where(task), {}};
    for (const Node& n : list.items()) {
      for (const auto& [name, at] : choice.names)
        if (name == n.text())
          throw ConfigError(n.where(), "variant '" + name + "' of '" + task + "' is named twice");
      choice.names.emplace_back(n.text(), n.where());
    }
    out.push_back(std::move(choice));
  }
  return out;
}

// The top level's settings: seed, scene, rates and plugin_paths (paths made absolute in
// spec.config, as config.resolved.yaml shows them).
void read_settings(ExperimentSpec& spec, const LoadOptions& options) {
  const Node& c = spec.config;
  spec.name = safe_name(c.at("experiment").text(), c.at("experiment").where(), "experiment");
  if (const Node* s = c.find("seed")) spec.seed = s->as_uint64();
  if (options.seed) {
    spec.seed = *options.seed;
    spec.config["seed"] =
        Node::scalar(std::to_string(*options.seed), {"<command line: --seed>", 0, 0});
  }
  if (const Node* s = c.find("scene"); s && !s->is_null()) {
    spec.scene = resolve_path(*s);
    spec.config["scene"] = Node::scalar(spec.scene, s->where());
  }
  if (const Node* p = c.find("physics_hz")) spec.physics_hz = positive(*p, "physics_hz", kMaxHz);
  if (const Node* p = c.find("control_hz")) spec.control_hz = positive(*p, "control_hz", kMaxHz);
  if (const Node* p = c.find("record_hz")) spec.record_hz = positive(*p, "record_hz", kMaxHz);
  if (const Node* p = c.find("control_hz"))
    period_of(spec.control_hz, spec.physics_hz, *p, "control_hz");
  if (const Node* p = c.find("record_hz"))
    period_of(spec.record_hz, spec.physics_hz, *p, "record_hz");
  if (const Node* paths = c.find("plugin_paths")) {
    if (!paths->is_sequence() && !paths->is_null())
      throw ConfigError(paths->where(), "plugin_paths must be a list of directories");
    Node absolute = Node::of_type(Node::Type::Sequence, paths->where());
    for (const Node& p : paths->items()) {
      spec.plugin_paths.push_back(resolve_path(p));
      absolute.push_back(Node::scalar(spec.plugin_paths.back(), p.where()));
    }
    spec.config["plugin_paths"] = absolute;
  }
}

// Plugin instance `name` (`entry` of `plugins`), its type found by `loader`, its rate checked
// against the experiment's; its path parameters made absolute in spec.config.
PluginInstance read_plugin(ExperimentSpec& spec, PluginLoader& loader, const Node& plugins,
                           const std::string& name, const Node& entry) {
  const std::string owner = "plugin instance '" + name + "'";
  check_keys(entry, {"plugin", "rate_hz", "params"}, owner);
  const Node& type = entry.at("plugin");
  PluginInstance inst;
  inst.name = safe_name(name, plugins.key_where(name), "plugin instance");
  inst.where = plugins.key_where(name);
  try {
    inst.type = loader.find(type.text());
  } catch (const PluginError& e) {
    throw ConfigError(type.where(), e.what());
  }
  for (const std::string& s : loader.scan().shadowed)
    if (s.rfind("plugin '" + inst.type.name + "' ", 0) == 0) spec.warnings.push_back(s);
  const Node* params = entry.find("params");
  inst.params =
      Params(inst.type.parameters, params ? *params : Node::of_type(Node::Type::Map, entry.where()),
             owner + " (" + inst.type.name + ")");
  // Paths written relative to their file are absolute in config.resolved.yaml.
  for (const ParamSpec& ps : inst.type.parameters)
    if (ps.type == ParamType::Path && inst.params.given(ps.name) &&
        !inst.params.get_path(ps.name).empty())
      spec.config["plugins"][name]["params"][ps.name] =
          Node::scalar(inst.params.get_path(ps.name), inst.params.where(ps.name));
  inst.rate_hz = spec.control_hz;
  if (const Node* r = entry.find("rate_hz")) {
    inst.rate_hz = positive(*r, "rate_hz", kMaxHz);
    inst.period_ticks = period_of(inst.rate_hz, spec.physics_hz, *r, "rate_hz");
  } else {
    inst.period_ticks = std::llround(spec.physics_hz / spec.control_hz);
  }
  return inst;
}

// Phase `name` (`p` of `phases`), which runs every one of `task_names` unless it lists its own.
PhaseSpec read_phase(const ExperimentSpec& spec, const Node& phases, const std::string& name,
                     const Node& p, const std::vector<std::string>& task_names) {
  const std::string owner = "phase '" + name + "'";
  check_keys(p,
             {"attempts", "learn", "takeover_s", "hypothesis", "time_limit_s", "tasks", "variants"},
             owner);
  PhaseSpec ph;
  ph.name = safe_name(name, phases.key_where(name), "phase");
  ph.where = phases.key_where(name);
  ph.attempts = static_cast<int>(p.at("attempts").as_int(0, kMaxAttempts));
  if (const Node* v = p.find("learn")) ph.learn = v->as_bool();
  if (const Node* v = p.find("hypothesis")) ph.hypothesis = v->as_bool();
  if (const Node* v = p.find("takeover_s"); v && !v->is_null()) {
    ph.takeover_s = v->as_double();
    if (ph.takeover_s < 0 || ph.takeover_s > kMaxSeconds)
      throw ConfigError(v->where(), "takeover_s must be in [0, 1e6] s (or null: teacher only)");
    // The arbiter decides at control ticks: a time between two is a time it never sees.
    whole_periods(*v, ph.takeover_s, spec.control_hz, "takeover_s");
  }
  if (const Node* v = p.find("time_limit_s")) {
    ph.time_limit_s = positive(*v, "time_limit_s", kMaxSeconds);
    whole_periods(*v, ph.time_limit_s, spec.physics_hz, "time_limit_s");
  }
  if (const Node* v = p.find("tasks")) {
    if (!v->is_sequence())
      throw ConfigError(v->where(), "tasks must be a list of task instance names");
    for (const Node& t : v->items()) {
      if (std::find(task_names.begin(), task_names.end(), t.text()) == task_names.end()) {
        std::string msg =
            "phase '" + name + "' names task '" + t.text() + "', which is no task instance";
        std::string near = closest_match(t.text(), task_names);
        if (!near.empty()) msg += "; did you mean '" + near + "'?";
        throw ConfigError(t.where(), msg);
      }
      ph.tasks.push_back(t.text());
    }
  } else {
    ph.tasks = task_names;
  }
  if (const Node* v = p.find("variants")) ph.variants = phase_variants(*v, name, ph.tasks);
  if (ph.learn && ph.tasks.empty() && ph.attempts > 0)
    throw ConfigError(p.find("learn")->where(),
                      "phase '" + name +
                          "' learns, but runs no task: nothing judges its "
                          "attempts, so nothing learnt is ever committed (add a task instance)");
  return ph;
}

}  // namespace

ExperimentSpec load_experiment_spec(const std::string& path, const LoadOptions& options) {
  return experiment_spec(load_experiment(path, options.overrides), options);
}

ExperimentSpec experiment_spec(Node config, const LoadOptions& options) {
  ExperimentSpec spec;
  spec.config = std::move(config);
  const Node& c = spec.config;
  // A sweep file given where an experiment belongs: say so, not "did you mean 'seed'?".
  if (c.is_map() && c.find("studies") && !c.find("experiment"))
    throw ConfigError(c.key_where("studies"),
                      "this is a sweep file, not an experiment: run it with 'hebbsim sweep FILE "
                      "--out DIR' (--list shows its runs)");
  check_keys(c,
             {"experiment", "description", "seed", "scene", "physics_hz", "control_hz", "record_hz",
              "plugin_paths", "plugins", "phases"},
             "the experiment");
  read_settings(spec, options);

  PluginLoader loader(options.plugin_paths, spec.plugin_paths);
  const Node& plugins = c.at("plugins");
  if (!plugins.is_map() || plugins.entries().empty())
    throw ConfigError(plugins.where(),
                      "plugins must be a map of instance name to {plugin: ..., params: ...}");
  for (const auto& [name, entry] : plugins.entries()) {
    if (entry.is_null()) continue;  // `name: null` removes an instance a base file declared
    spec.plugins.push_back(read_plugin(spec, loader, plugins, name, entry));
  }
  // Phase order, stable within a kind (the declared order).
  std::stable_sort(spec.plugins.begin(), spec.plugins.end(),
                   [](const PluginInstance& a, const PluginInstance& b) {
                     return static_cast<int>(a.type.kind) < static_cast<int>(b.type.kind);
                   });

  std::vector<std::string> task_names;
  for (const auto& p : spec.plugins)
    if (p.type.kind == Kind::Task) task_names.push_back(p.name);

  const Node& phases = c.at("phases");
  if (!phases.is_map() || phases.entries().empty())
    throw ConfigError(phases.where(), "phases must be a map of phase name to {attempts: N, ...}");
  for (const auto& [name, p] : phases.entries())
    spec.phases.push_back(read_phase(spec, phases, name, p, task_names));
  return spec;
}

}  // namespace hebbsim
