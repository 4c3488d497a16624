// hebbsim compare BASE OTHER [CONDITION ...]: a sweep (a diagnostic) against its baseline,
// condition by condition. Both must have run the same seeds: attempt i of a seed starts from
// the same place towards the same target in both (per-attempt random streams), so beside
// the difference over seeds (the seed the unit of replication) the attempts are paired.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <hebbsim/config.hpp>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "report/csv.hpp"
#include "run_dir.hpp"
#include "stats.hpp"
#include "text.hpp"

namespace hebbsim::cli {

namespace {

namespace fs = std::filesystem;

// One condition of a sweep.json (at one grid cell) and the runs it counted, by seed.
struct SweepCondition {
  std::string sweep, name, phase;  // sweep: its directory
  std::vector<std::string> cell;   // the grid values; none without a grid
  std::map<std::uint64_t, std::string> runs;
};

// One run's attempts of a phase, in order: success, and where each started (when the task
// writes it).
struct Attempts {
  std::vector<bool> success;
  std::vector<std::string> starts;
};

// The conditions with attempts, in the file's order.
std::vector<SweepCondition> read_sweep(const std::string& dir) {
  const std::string path = dir + "/sweep.json";
  const nlohmann::json sweep = read_json_file(path);
  std::vector<SweepCondition> out;
  try {
    for (const nlohmann::json& c : sweep.at("conditions")) {
      if (c.at("attempts").get<int>() == 0) continue;
      SweepCondition sc{dir, c.at("condition"), c.at("phase"), {}, {}};
      if (c.contains("cell")) sc.cell = c["cell"].get<std::vector<std::string>>();
      for (const nlohmann::json& s : c.at("per_seed"))
        sc.runs[s.at("seed").get<std::uint64_t>()] = dir + "/" + s.at("run").get<std::string>();
      out.push_back(std::move(sc));
    }
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError({path, 0, 0}, std::string("not a sweep's table (") + e.what() +
                                        "); `hebbsim sweep FILE --out DIR --gather` writes it");
  }
  return out;
}

Attempts read_attempts(const std::string& run, const std::string& phase) {
  const CsvTable t = CsvTable::read(run + "/attempts.csv");
  const bool has_starts = t.has("start_x") && t.has("start_y");
  Attempts a;
  for (size_t i = 0; i < t.rows(); ++i) {
    if (t.at(i, "phase") != phase) continue;
    a.success.push_back(t.at(i, "success") == "1");
    if (has_starts)
      a.starts.push_back(t.at(i, "start_x") + ";" + t.at(i, "start_y") + ";" +
                         (t.has("target") ? t.at(i, "target") : ""));
  }
  return a;
}

// One row of the comparison.
struct Compared {
  SweepCondition condition;  // a copy: the sweeps read are gone when it is printed
  std::string other_name;    // the condition of `other` it is compared with
  int k_base = 0, k_other = 0, n = 0;
  OverSeeds difference;  // other - base, per seed
  int only_base = 0, only_other = 0;
  double p = 1;
};

Compared compare(const SweepCondition& a, const SweepCondition& b) {
  auto refuse = [&](const std::string& why) {
    throw ConfigError(
        {"<command line>", 0, 0},
        a.name + ": the two sweeps did not run the same seeds and attempts (" + why + ")");
  };
  if (a.runs.empty()) refuse("no finished run");
  Compared c;
  c.condition = a, c.other_name = b.name;
  std::vector<double> diffs;
  for (const auto& [seed, run] : a.runs) {
    const auto there = b.runs.find(seed);
    if (there == b.runs.end()) refuse(fmt::format("seed {} only in {}", seed, a.sweep));
    const Attempts x = read_attempts(run, a.phase), y = read_attempts(there->second, b.phase);
    if (x.success.size() != y.success.size() || x.success.empty())
      refuse(
          fmt::format("seed {}: {} attempts against {}", seed, x.success.size(), y.success.size()));
    if (!x.starts.empty() && !y.starts.empty() && x.starts != y.starts)
      refuse(fmt::format("seed {}: the attempts did not start alike", seed));
    int kx = 0, ky = 0;
    for (size_t i = 0; i < x.success.size(); ++i) {
      kx += x.success[i], ky += y.success[i];
      c.only_base += x.success[i] && !y.success[i];
      c.only_other += !x.success[i] && y.success[i];
    }
    c.k_base += kx, c.k_other += ky, c.n += static_cast<int>(x.success.size());
    diffs.push_back(double(ky - kx) / static_cast<double>(x.success.size()));
  }
  if (b.runs.size() != a.runs.size()) refuse("seeds only in " + b.sweep);
  c.difference = over_seeds(diffs);
  c.p = mcnemar_exact(c.only_base, c.only_other);
  return c;
}

// Every condition of `base` named (all when none is), against the same one of `other`; a
// name written A=B compares A of `base` with B of `other`.
std::vector<Compared> compare_sweeps(const std::string& base, const std::string& other,
                                     const std::vector<std::string>& names) {
  const std::vector<SweepCondition> a = read_sweep(base), b = read_sweep(other);
  auto find = [&b](const std::string& name, const SweepCondition& c) {
    for (const SweepCondition& x : b)
      if (x.name == name && x.cell == c.cell) return &x;
    return static_cast<const SweepCondition*>(nullptr);
  };
  std::vector<Compared> rows;
  for (const std::string& names_given : names) {
    const size_t equals = names_given.find('=');
    const std::string name = names_given.substr(0, equals);
    const std::string other_name =
        equals == std::string::npos ? name : names_given.substr(equals + 1);
    const size_t before = rows.size();
    for (const SweepCondition& c : a)
      if (c.name == name) {
        const SweepCondition* there = find(other_name, c);
        if (!there) {  // one of its grid cells is missing in `other`: refused below
          rows.resize(before);
          break;
        }
        rows.push_back(compare(c, *there));
      }
    if (rows.size() == before)
      throw ConfigError({"<command line>", 0, 0},
                        "condition " + names_given + " is not in both sweeps");
  }
  if (names.empty())
    for (const SweepCondition& c : a)
      if (const SweepCondition* there = find(c.name, c)) rows.push_back(compare(c, *there));
  return rows;
}

// A sweep's name in the table: its directory's (as given, without a trailing '/').
std::string sweep_name(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  return markdown_cell(p.filename().string());
}

// A condition's name (and the other's, when it has another), its grid cell's values after it.
std::string row_name(const Compared& c) {
  std::string s = markdown_cell(c.condition.name);
  if (c.other_name != c.condition.name) s += " → " + markdown_cell(c.other_name);
  for (const std::string& v : c.condition.cell) s += " " + markdown_cell(v);
  return s;
}

std::string rate(int k, int n) { return fmt::format("{}/{} = {:.1f} %", k, n, 100.0 * k / n); }

void print_markdown(const std::string& base, const std::string& other,
                    const std::vector<Compared>& rows) {
  const std::string na = sweep_name(base), nb = sweep_name(other);
  std::cout << "| condition | " << na << " | " << nb << " | difference over seeds (t 95 %) "
            << "| paired: only " << na << " / only " << nb << ", exact McNemar p |\n"
            << "|---|---|---|---|---|\n";
  for (const Compared& c : rows) {
    const OverSeeds& d = c.difference;
    std::string difference = fmt::format("{:+.1f}", 100 * d.mean);
    if (std::isfinite(d.lo))
      difference += fmt::format(" ({:+.1f} to {:+.1f})", 100 * d.lo, 100 * d.hi);
    std::cout << "| " << row_name(c) << " | " << rate(c.k_base, c.n) << " | "
              << rate(c.k_other, c.n) << " | " << difference << " | " << c.only_base << " / "
              << c.only_other << ", p = " << fmt::format("{:.2g}", c.p) << " |\n";
  }
}

nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}

void print_json(const std::string& base, const std::string& other,
                const std::vector<Compared>& rows) {
  nlohmann::ordered_json out{
      {"base", base}, {"other", other}, {"conditions", nlohmann::ordered_json::array()}};
  for (const Compared& c : rows) {
    const OverSeeds& d = c.difference;
    nlohmann::ordered_json row{{"condition", c.condition.name}, {"other_condition", c.other_name}};
    if (!c.condition.cell.empty()) row["cell"] = c.condition.cell;
    row.update(
        nlohmann::ordered_json{{"phase", c.condition.phase},
                               {"seeds", d.seeds},
                               {"attempts", c.n},
                               {"base_successes", c.k_base},
                               {"other_successes", c.k_other},
                               {"difference", d.mean},
                               {"difference95", {number_or_null(d.lo), number_or_null(d.hi)}},
                               {"only_base", c.only_base},
                               {"only_other", c.only_other},
                               {"mcnemar_p", c.p}});
    out["conditions"].push_back(row);
  }
  std::cout << out.dump(2) << "\n";
}

}  // namespace

Action add_compare(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "compare",
      "a sweep against its baseline, condition by condition: both rates, the "
      "difference over seeds (t 95 %) and the exact McNemar test over paired attempts");
  struct Args {
    std::string base, other;
    std::vector<std::string> conditions;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("BASE", args->base, "the baseline sweep's --out directory")->required();
  cmd->add_option("OTHER", args->other, "the other sweep's --out directory (the same seeds)")
      ->required();
  cmd->add_option("CONDITION", args->conditions,
                  "conditions to compare (default: all in both); A=B compares A of BASE with B "
                  "of OTHER");
  cmd->add_flag("--json", args->json, "print JSON instead of a Markdown table");
  cmd->footer(
      "Exit status 2 when a sweep cannot be read or the two did not run the same seeds "
      "and attempts.");
  return [args]() {
    const std::vector<Compared> rows = compare_sweeps(args->base, args->other, args->conditions);
    (args->json ? print_json : print_markdown)(args->base, args->other, rows);
    return 0;
  };
}

}  // namespace hebbsim::cli
