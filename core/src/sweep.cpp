// The sweep file (studies, grid, report) and the plan of runs it makes.
#include "sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <hebbsim/files.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "experiment.hpp"
#include "grid.hpp"
#include "record/fingerprint.hpp"
#include "run_dir.hpp"

namespace fs = std::filesystem;

namespace hebbsim {

namespace {

std::string hash_text(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return fmt::format("{:016x}", h);
}

// The first place where two configurations differ ("plugins.task.params.p_success: 0.5 ->
// 0.7"), or "".
std::string first_difference(const Node& was, const Node& now, const std::string& path) {
  auto show = [](const Node& n) {
    return n.is_scalar() ? n.text() : n.is_null() ? "nothing" : "...";
  };
  const std::string at = path.empty() ? "the top" : path;
  if (was.type() != now.type() || (was.is_scalar() && was.text() != now.text()))
    return at + ": " + show(was) + " -> " + show(now);
  if (was.is_sequence()) {
    if (was.items().size() != now.items().size()) return at + ": a list of another length";
    for (size_t i = 0; i < was.items().size(); ++i) {
      std::string d =
          first_difference(was.items()[i], now.items()[i], path + "[" + std::to_string(i) + "]");
      if (!d.empty()) return d;
    }
  }
  if (was.is_map()) {
    const std::string prefix = path.empty() ? "" : path + ".";
    for (const auto& [k, v] : now.entries()) {
      const Node* w = was.find(k);
      if (!w) return prefix + k + ": new";
      std::string d = first_difference(*w, v, prefix + k);
      if (!d.empty()) return d;
    }
    for (const auto& [k, v] : was.entries())
      if (!now.has(k)) return prefix + k + ": removed";
  }
  return "";
}

// Loads every study with every grid cell as `hebbsim run` will: a bad path or value is an
// error in the sweep file; the phases give each run's expected cost. A study with demos_from
// must decide its demonstrations as its source does, in every cell.
void check_studies(SweepSpec& spec, const std::vector<std::vector<SetOrigin>>& cell_origins,
                   const std::vector<std::vector<SetOrigin>>& study_origins,
                   const std::vector<Location>& demos_from_at,
                   const std::vector<std::string>& plugin_paths) {
  std::map<std::string, std::vector<Node>> demonstrations;  // study -> per cell
  for (size_t s = 0; s < spec.studies.size(); ++s) {
    StudySpec& st = spec.studies[s];
    for (size_t c = 0; c < spec.cells.size(); ++c) {
      LoadOptions load;
      load.plugin_paths = plugin_paths;
      std::vector<SetOrigin> origins = study_origins[s];
      origins.insert(origins.end(), cell_origins[c].begin(), cell_origins[c].end());
      for (const SetOrigin& o : origins) load.overrides.push_back(o.assignment);
      try {
        const ExperimentSpec e = load_experiment_spec(st.experiment, load);
        double cost = 0;
        for (const PhaseSpec& p : e.phases) cost += p.attempts * p.time_limit_s;
        st.cost.push_back(cost);
        Node config = e.config;
        config.erase("seed");  // every run sets its own
        st.configs.push_back(config.to_yaml());
        st.scenes.push_back(e.scene.empty() ? "" : hash_text(load_experiment(e.scene).to_yaml()));
        demonstrations[st.name].push_back(demonstration_config(e));
        if (const int from = st.demos_cell(c); from >= 0) {
          if (std::none_of(e.phases.begin(), e.phases.end(),
                           [](const PhaseSpec& p) { return p.learn; }))
            throw ConfigError(
                demos_from_at[s],
                "study '" + st.name + "' learns in no phase: it has no use for demonstrations");
          const std::string diff =
              first_difference(demonstrations.at(st.demos_from).at(static_cast<size_t>(from)),
                               demonstrations[st.name].back(), "");
          const std::string source = st.demos_from == st.name
                                         ? "its first grid cell (" + spec.cells[0].dir + ")"
                                         : "'" + st.demos_from + "'";
          if (!diff.empty())
            throw ConfigError(
                demos_from_at[s],
                fmt::format(
                    "study '{}'{} cannot learn from the demonstrations of {}: they differ in "
                    "more than their networks ({}); only network plugins, phases that do "
                    "not learn and hypothesis flags may differ",
                    st.name, spec.cells[c].dir.empty() ? "" : " in grid cell " + spec.cells[c].dir,
                    source, diff));
        }
      } catch (const ConfigError& e) {
        for (const SetOrigin& o : origins)
          if (e.where().file == "<command line: --set " + o.assignment + ">")
            throw ConfigError(o.where,
                              e.message() + " (study '" + st.name + "', " + o.assignment + ")");
        throw;
      }
    }
  }
}

}  // namespace

bool run_done(const std::string& dir) {
  try {
    const nlohmann::json status = read_json_file(dir + "/status.json");
    return status.is_object() && status.value("status", "") == "complete";
  } catch (const std::exception&) {
    return false;
  }
}

std::pair<int, int> phase_counts(const std::string& dir, const std::string& phase) {
  for (const auto& [name, counts] : checked_phase_counts(dir))
    if (name == phase) return counts;
  throw std::runtime_error(dir + "/summary.json has no phase '" + phase + "'");
}

namespace {

// Why the finished run `r` may not be counted, or "".
std::string unusable(const SweepSpec& spec, const std::vector<PlannedRun>& plan,
                     const PlannedRun& r) {
  if (!fs::exists(r.dir)) return "";
  const std::string stored = r.dir + "/sweep_run.json";
  if (!fs::exists(stored))
    return "it has no sweep_run.json, so the settings it ran with are unknown";
  try {
    const nlohmann::json was = read_json_file(stored);
    if (was.value("fingerprint", "") != r.fingerprint) {
      const std::string diff =
          first_difference(parse_yaml_string(was.value("config", ""), "sweep_run.json"),
                           parse_yaml_string(r.study->configs[r.cell], "the sweep file"), "");
      if (!diff.empty()) return "its study changed since it ran (" + diff + ")";
      const std::string& scene = r.study->scenes[r.cell];
      if (was.value("scene", "") != scene)
        return was.contains("scene") ? "its scene file changed since it ran"
                                     : "it ran before sweeps recorded its scene file's contents";
      if (!r.needs().empty()) {
        std::string names;
        for (int n : r.needs())
          names += (names.empty() ? "" : ", ") + plan[static_cast<size_t>(n)].name(spec);
        return "what it starts from changed since it ran (it needs " + names + ")";
      }
      return "it ran with other settings (fingerprint " + was.value("fingerprint", "?") + ", now " +
             r.fingerprint + ")";
    }
    checked_phase_counts(r.dir, true);  // every file as the run wrote it, hash by hash
    for (const ConditionSpec& c : r.study->conditions) phase_counts(r.dir, c.phase);
    if (r.records_demos && !fs::exists(r.dir + "/demos.h5"))
      return "it has no demos.h5: it ran before another study learned from its demonstrations";
  } catch (const std::exception& e) {
    return std::string("it is not a whole run: ") + e.what();
  }
  return "";
}

std::string fingerprint_of(const std::string& config, const std::string& scene, std::uint64_t seed,
                           const std::string& from) {
  // Without a scene, the text hashed before scenes were: such runs still count.
  return hash_text(config + (scene.empty() ? "" : "\nscene " + scene) + "\nseed " +
                   std::to_string(seed) + "\nfrom " + from);
}

}  // namespace

void refuse_unusable_runs(const SweepSpec& spec, const std::vector<PlannedRun>& plan,
                          const std::vector<int>& which) {
  std::string list;
  size_t count = 0;
  for (size_t i = 0; i < plan.size(); ++i) {
    const PlannedRun& r = plan[i];
    if (!which.empty() && std::find(which.begin(), which.end(), static_cast<int>(i)) == which.end())
      continue;
    const std::string why = unusable(spec, plan, r);
    if (why.empty()) continue;
    if (++count <= 10) list += "\n  " + r.dir + ": " + why;
  }
  if (count == 0) return;
  if (count > 10) list += fmt::format("\n  ... and {} more", count - 10);
  throw ConfigError({"<command line: --out>", 0, 0},
                    fmt::format("{} finished runs cannot be counted in this sweep:{}\nremove them "
                                "to run them again, or use another --out",
                                count, list));
}

std::string sweep_run_json(const PlannedRun& run) {
  nlohmann::ordered_json j{{"study", run.study->name},
                           {"seed", run.seed},
                           {"fingerprint", run.fingerprint},
                           {"config", run.study->configs[run.cell]}};
  if (!run.study->scenes[run.cell].empty()) j["scene"] = run.study->scenes[run.cell];
  return j.dump(2) + "\n";
}

namespace {

// One condition of a study: the phase whose counts it reports, and the paper's figure.
ConditionSpec read_condition(const std::string& name, const Node& c) {
  check_keys(c, {"phase", "label", "paper", "paper_inferred", "paper_note", "by"},
             "condition '" + name + "'");
  ConditionSpec cs;
  cs.name = name;
  cs.phase = c.at("phase").text();
  if (const Node* l = c.find("label")) cs.label = l->text();
  if (const Node* p = c.find("paper")) {
    cs.paper = p->as_double();
    if (!(cs.paper >= 0 && cs.paper <= 1))
      throw ConfigError(p->where(), "paper: a success rate from 0 to 1");
  }
  if (const Node* p = c.find("paper_inferred")) cs.paper_inferred = p->as_bool();
  if (const Node* p = c.find("paper_note")) cs.paper_note = p->text();
  if (const Node* p = c.find("by")) {
    cs.by = p->text();
    if (cs.by.empty() || cs.by == "phase" || cs.by == "success")
      throw ConfigError(p->where(),
                        "by: a column of attempts.csv that the task writes "
                        "(e.g. target), not '" +
                            cs.by + "'");
  }
  return cs;
}

// Study `name` (entry `s` of `studies`), which may name only the studies already in `spec`.
// Where each of its `set:` assignments is written goes to `origins`, where its demos_from is
// written to `demos_from_at`.
StudySpec read_study(const Node& studies, const std::string& name, const Node& s,
                     const SweepSpec& spec, std::vector<SetOrigin>& origins,
                     Location& demos_from_at) {
  auto listed = [&](const std::string& study) {  // among the studies read so far
    return std::any_of(spec.studies.begin(), spec.studies.end(),
                       [&](const StudySpec& o) { return o.name == study; });
  };
  check_keys(s, {"experiment", "set", "weights_from", "weights_file", "demos_from", "conditions"},
             "study '" + name + "'");
  StudySpec st;
  st.name = name;
  if (!is_safe_name(name))
    throw ConfigError(studies.key_where(name), "study '" + name + "' is not a safe file name (" +
                                                   kSafeNameRule + "): it names run directories");
  st.experiment = resolve_path(s.at("experiment"));
  if (!fs::is_regular_file(st.experiment))
    throw ConfigError(s.at("experiment").where(), "no experiment file '" + st.experiment + "'");
  if (const Node* set = s.find("set")) {
    if (!set->is_sequence())
      throw ConfigError(set->where(),
                        "set: a list of assignments ([path.to.key=value, ...]), "
                        "as --set takes them");
    for (const Node& i : set->items()) {
      if (i.text().find('=') == std::string::npos)
        throw ConfigError(i.where(), "expected path.to.key=value, found '" + i.text() + "'");
      st.sets.push_back(i.text());
      origins.push_back({i.text(), i.where()});
    }
  }
  if (const Node* w = s.find("weights_from")) {
    st.weights_from = w->text();
    if (!listed(st.weights_from))
      throw ConfigError(
          w->where(), "weights_from '" + st.weights_from + "' must name a study listed before it");
    st.weights_file = s.at("weights_file").text();
  }
  if (const Node* d = s.find("demos_from")) {
    st.demos_from = d->text();
    demos_from_at = d->where();
    if (st.demos_from != name && !listed(st.demos_from))
      throw ConfigError(d->where(), "demos_from '" + st.demos_from +
                                        "' must name a study listed before it, or this one");
  }
  const Node& conditions = s.at("conditions");
  if (!conditions.is_map())
    throw ConfigError(conditions.where(),
                      "conditions must be a map of condition name to {phase: ...}");
  for (const auto& [cname, c] : conditions.entries())
    st.conditions.push_back(read_condition(cname, c));
  return st;
}

// comparisons: [[from, to], ...], condition names of this sweep.
std::vector<Comparison> read_comparisons(const Node& list, const SweepSpec& spec) {
  if (!list.is_sequence())
    throw ConfigError(list.where(), "comparisons must be a list of [from, to] conditions");
  std::vector<Comparison> comparisons;
  for (const Node& pair : list.items()) {
    if (!pair.is_sequence() || pair.items().size() != 2)
      throw ConfigError(pair.where(), "a comparison is [from, to]: two condition names");
    Comparison cmp;
    for (size_t i = 0; i < 2; ++i) {
      const std::string name = pair.items()[i].text();
      bool known = false;
      for (const StudySpec& st : spec.studies)
        for (const ConditionSpec& c : st.conditions) known |= c.name == name;
      if (!known)
        throw ConfigError(pair.items()[i].where(), "no condition '" + name + "' in this sweep");
      (i ? cmp.to : cmp.from) = name;
    }
    comparisons.push_back(cmp);
  }
  return comparisons;
}

// report: which studies the report's trajectories, pixel weights and baseline come from.
void read_report(const Node& r, SweepSpec& spec) {
  check_keys(r, {"trajectories", "pixel_weights", "baseline"}, "report");
  auto study = [&](const Node& n) {
    const std::string name = n.text();
    if (std::none_of(spec.studies.begin(), spec.studies.end(),
                     [&](const StudySpec& s) { return s.name == name; }))
      throw ConfigError(n.where(),
                        "report names study '" + name + "', which the sweep does not have");
    return name;
  };
  if (const Node* t = r.find("trajectories")) {
    check_keys(*t, {"study", "phase"}, "report.trajectories");
    spec.trajectory_study = study(t->at("study"));
    spec.trajectory_phase = t->at("phase").text();
  }
  if (const Node* p = r.find("pixel_weights")) spec.pixel_weight_study = study(*p);
  if (const Node* b = r.find("baseline")) spec.baseline_study = study(*b);
}

}  // namespace

SweepSpec load_sweep(const std::string& path, const std::vector<std::string>& plugin_paths) {
  Node root = load_experiment(path);
  // An experiment given where a sweep belongs: say so, not "unknown key 'experiment'".
  if (root.is_map() && root.find("experiment") && !root.find("studies"))
    throw ConfigError(root.key_where("experiment"),
                      "this is an experiment, not a sweep file: run it with 'hebbsim run FILE "
                      "--out DIR', or name it as a study's experiment in a sweep file");
  check_keys(
      root,
      {"sweep", "description", "seeds", "first_seed", "studies", "grid", "comparisons", "report"},
      "the sweep");
  SweepSpec spec;
  spec.name = root.at("sweep").text();
  if (!is_safe_name(spec.name))
    throw ConfigError(root.at("sweep").where(),
                      "sweep '" + spec.name + "' is not a safe file name (" + kSafeNameRule + ")");
  if (const Node* n = root.find("seeds")) spec.seeds = static_cast<int>(n->as_int(1, 1000000));
  if (const Node* n = root.find("first_seed")) spec.first_seed = n->as_uint64();
  const Node& studies = root.at("studies");
  if (!studies.is_map())
    throw ConfigError(studies.where(), "studies must be a map of study name to {experiment: ...}");
  if (studies.entries().empty()) throw ConfigError(studies.where(), "a sweep needs a study");
  std::vector<std::vector<SetOrigin>> study_origins;
  std::vector<Location> demos_from_at;
  for (const auto& [name, s] : studies.entries()) {
    study_origins.emplace_back();
    demos_from_at.emplace_back();
    spec.studies.push_back(
        read_study(studies, name, s, spec, study_origins.back(), demos_from_at.back()));
  }
  std::vector<std::vector<SetOrigin>> cell_origins = {{}};
  spec.cells = {GridCell{}};
  if (const Node* g = root.find("grid")) {
    Grid grid = expand_grid(*g);
    spec.grid = std::move(grid.axes);
    spec.cells = std::move(grid.cells);
    cell_origins = std::move(grid.origins);
  }
  if (const Node* list = root.find("comparisons")) spec.comparisons = read_comparisons(*list, spec);
  if (const Node* r = root.find("report")) read_report(*r, spec);
  check_studies(spec, cell_origins, study_origins, demos_from_at, plugin_paths);
  return spec;
}

std::string PlannedRun::name(const SweepSpec& spec) const {
  const std::string& cell_dir = spec.cells[cell].dir;
  return study->name + (cell_dir.empty() ? "" : " " + cell_dir) + " seed " + std::to_string(seed);
}

std::vector<PlannedRun> plan_sweep(const SweepSpec& spec, const std::string& out, int seeds) {
  if (seeds < 1 || spec.first_seed > UINT64_MAX - static_cast<std::uint64_t>(seeds - 1))
    throw ConfigError({"<command line: --seeds>", 0, 0},
                      fmt::format("{} seeds from first_seed {} go past the largest seed, 2^64 - 1",
                                  seeds, spec.first_seed));
  const std::uint64_t total =
      std::uint64_t(spec.studies.size()) * spec.cells.size() * static_cast<std::uint64_t>(seeds);
  if (total > kMaxRuns)
    throw ConfigError({"<command line: --seeds>", 0, 0},
                      fmt::format("{} studies x {} grid cells x {} seeds are {} runs, more than "
                                  "the {} one sweep may have",
                                  spec.studies.size(), spec.cells.size(), seeds, total, kMaxRuns));
  std::vector<PlannedRun> runs;
  std::map<std::string, size_t> index;  // "study/cell/seed"
  auto key = [](const std::string& study, size_t cell, std::uint64_t seed) {
    return fmt::format("{}/{}/{}", study, cell, seed);
  };
  for (const StudySpec& st : spec.studies)
    for (size_t c = 0; c < spec.cells.size(); ++c)
      for (int i = 0; i < seeds; ++i) {
        PlannedRun r;
        r.study = &st;
        r.cell = c;
        r.seed = spec.first_seed + static_cast<std::uint64_t>(i);
        const std::string& cell_dir = spec.cells[c].dir;
        r.dir = out + "/runs/" + st.name + (cell_dir.empty() ? "" : "/" + cell_dir) + "/seed" +
                std::to_string(r.seed);
        r.sets = st.sets;
        r.sets.insert(r.sets.end(), spec.cells[c].sets.begin(), spec.cells[c].sets.end());
        r.cost = st.cost.at(c);
        auto source = [&](const std::string& study, size_t cell) {
          return static_cast<int>(index.at(key(study, cell, r.seed)));
        };
        if (!st.weights_from.empty()) r.weights_run = source(st.weights_from, c);
        if (const int from = st.demos_cell(c); from >= 0) {
          r.demos_run = source(st.demos_from, static_cast<size_t>(from));
          // A source that replays in turn learned from the run that simulated them.
          if (runs[static_cast<size_t>(r.demos_run)].demos_run >= 0)
            r.demos_run = runs[static_cast<size_t>(r.demos_run)].demos_run;
          runs[static_cast<size_t>(r.demos_run)].records_demos = true;
        }
        std::string from =
            r.weights_run < 0 ? "" : runs[static_cast<size_t>(r.weights_run)].fingerprint;
        if (r.demos_run >= 0)
          from += "\ndemos " + runs[static_cast<size_t>(r.demos_run)].fingerprint;
        for (int n : r.needs()) r.level = std::max(r.level, runs[static_cast<size_t>(n)].level + 1);
        r.fingerprint = fingerprint_of(st.configs.at(c), st.scenes.at(c), r.seed, from);
        index[key(st.name, c, r.seed)] = runs.size();
        runs.push_back(r);
      }
  // A run's cost counts the longest chain waiting on it: it should start first. Runs come
  // after what they need, so one pass from the end sees every chain whole.
  std::vector<double> longest_after(runs.size(), 0);
  for (size_t i = runs.size(); i-- > 0;) {
    runs[i].cost += longest_after[i];
    for (int n : runs[i].needs()) {
      double& l = longest_after[static_cast<size_t>(n)];
      l = std::max(l, runs[i].cost);
    }
  }
  // Level by level, keeping study order within one; `needs` follows the new positions.
  std::vector<size_t> order(runs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return runs[a].level < runs[b].level; });
  std::vector<int> position(runs.size());
  std::vector<PlannedRun> sorted;
  for (size_t i : order) position[i] = static_cast<int>(sorted.size()), sorted.push_back(runs[i]);
  for (PlannedRun& r : sorted)
    for (int* n : {&r.weights_run, &r.demos_run})
      if (*n >= 0) *n = position[static_cast<size_t>(*n)];
  return sorted;
}

int StudySpec::demos_cell(size_t cell) const {
  if (demos_from.empty() || (demos_from == name && cell == 0)) return -1;
  return demos_from == name ? 0 : static_cast<int>(cell);
}

std::vector<int> PlannedRun::needs() const {
  std::vector<int> runs;
  for (int n : {weights_run, demos_run})
    if (n >= 0 && std::find(runs.begin(), runs.end(), n) == runs.end()) runs.push_back(n);
  return runs;
}

}  // namespace hebbsim
