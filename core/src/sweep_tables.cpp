// results.csv, table.md and sweep.json: pooled from the run directories alone, so they
// are the same bytes however many ranks ran the sweep, and in whatever order.
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "report/csv.hpp"
#include "runner.hpp"
#include "stats.hpp"
#include "sweep.hpp"
#include "text.hpp"

namespace hebbsim {

namespace {

// One condition at one grid cell: its outcome per seed, attempt by attempt.
struct SeedOutcome {
  std::uint64_t seed = 0;
  std::string run;  // its directory, relative to the sweep's
  int k = 0, n = 0;
  std::vector<std::string> starts;  // per attempt: the cube's start and the target
  std::vector<bool> success;
  std::vector<std::string> by;  // per attempt: the condition's `by` column
  double rate() const { return n ? double(k) / n : 0.0; }
};

struct ConditionResult {
  const ConditionSpec* condition = nullptr;
  size_t cell = 0;
  std::vector<SeedOutcome> seeds;
  int k = 0, n = 0;
  std::vector<double> rates() const {
    std::vector<double> r;
    for (const SeedOutcome& s : seeds) r.push_back(s.rate());
    return r;
  }
};

// The attempts of `phase` in a finished run (its attempts.csv: `t`), in order (counts checked
// by phase_counts).
SeedOutcome read_outcome(const PlannedRun& r, const ConditionSpec& c, const CsvTable& t) {
  const std::string& phase = c.phase;
  SeedOutcome o;
  o.seed = r.seed;
  if (!c.by.empty() && !t.has(c.by))
    throw std::runtime_error("condition '" + c.name + "' is broken down by '" + c.by + "', but " +
                             r.dir + "/attempts.csv has no such column");
  std::tie(o.k, o.n) = phase_counts(r.dir, phase);
  const bool has_starts = t.has("start_x") && t.has("start_y");  // else never paired
  for (size_t i = 0; i < t.rows(); ++i) {
    if (t.at(i, "phase") != phase) continue;
    if (has_starts)
      o.starts.push_back(t.at(i, "start_x") + ";" + t.at(i, "start_y") + ";" +
                         (t.has("target") ? t.at(i, "target") : ""));
    o.success.push_back(t.at(i, "success") == "1");
    if (!c.by.empty()) o.by.push_back(t.at(i, c.by));
  }
  return o;
}

// Two conditions are paired when they ran the same seeds and every attempt started from
// the same place towards the same target: then they can be compared attempt by attempt.
bool paired(const ConditionResult& a, const ConditionResult& b) {
  if (a.seeds.size() != b.seeds.size() || a.seeds.empty()) return false;
  for (size_t s = 0; s < a.seeds.size(); ++s)
    if (a.seeds[s].seed != b.seeds[s].seed || a.seeds[s].starts != b.seeds[s].starts ||
        a.seeds[s].starts.empty())
      return false;
  return true;
}

// Attempts where only `a` succeeded, and only `b`.
std::pair<int, int> discordant(const ConditionResult& a, const ConditionResult& b) {
  int only_a = 0, only_b = 0;
  for (size_t s = 0; s < a.seeds.size(); ++s)
    for (size_t i = 0; i < a.seeds[s].success.size(); ++i) {
      only_a += a.seeds[s].success[i] && !b.seeds[s].success[i];
      only_b += !a.seeds[s].success[i] && b.seeds[s].success[i];
    }
  return {only_a, only_b};
}

std::string percent(double v) { return std::isfinite(v) ? fmt::format("{:.1f}", 100 * v) : "—"; }
std::string range(double lo, double hi, const char* unit = " %") {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return "—";
  return fmt::format("{}–{}{}", percent(lo), percent(hi), unit);
}
std::string signed_points(double v) {
  return std::isfinite(v) ? fmt::format("{:+.1f}", 100 * v) : "—";
}
nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}

std::string paper_cell(const ConditionSpec& c) {
  std::string paper = "—";
  if (c.paper >= 0)
    paper = fmt::format("{}{:.1f} %{}", c.paper_inferred ? "≈ " : "", 100 * c.paper,
                        c.paper_inferred ? " (inferred)" : "");
  if (!c.paper_note.empty())
    paper = c.paper >= 0 ? paper + " (" + c.paper_note + ")" : c.paper_note;
  return markdown_cell(paper);
}

// A condition broken down by its `by` column: per value, pooled and per seed. `cells`: the
// table row's first cells (the condition, its grid values), each ending in " | ".
nlohmann::ordered_json breakdown(const ConditionResult& res, const std::string& cells,
                                 std::ostringstream& md) {
  std::map<std::string, std::vector<std::pair<int, int>>> per_value;  // value -> (k, n) per seed
  for (size_t s = 0; s < res.seeds.size(); ++s)
    for (size_t i = 0; i < res.seeds[s].by.size(); ++i) {
      auto& seeds = per_value.try_emplace(res.seeds[s].by[i], res.seeds.size()).first->second;
      seeds[s].first += res.seeds[s].success[i];
      ++seeds[s].second;
    }
  nlohmann::ordered_json groups = nlohmann::ordered_json::array();
  for (const auto& [value, seeds] : per_value) {
    int k = 0, n = 0;
    std::vector<double> rates;
    std::string per_seed;
    for (const auto& [sk, sn] : seeds) {
      k += sk, n += sn;
      if (sn) rates.push_back(double(sk) / sn);
      per_seed += (per_seed.empty() ? "" : " ") + fmt::format("{}/{}", sk, sn);
    }
    const OverSeeds os = over_seeds(rates);
    const double lo = std::max(0.0, os.lo), hi = std::min(1.0, os.hi);
    md << "| " << cells << markdown_cell(value) << " | " << k << "/" << n << " | "
       << percent(n ? double(k) / n : NAN) << " % | " << range(lo, hi) << " | " << per_seed
       << " |\n";
    groups.push_back({{"value", value},
                      {"successes", k},
                      {"attempts", n},
                      {"over_seeds95", {number_or_null(lo), number_or_null(hi)}}});
  }
  return {{"column", res.condition->by}, {"groups", groups}};
}

// A grid cell's values as extra table cells (" v1 v2"), after a condition's name.
std::string cell_name(const SweepSpec& spec, size_t cell) {
  std::string s;
  for (const std::string& v : spec.cells[cell].values) s += " " + markdown_cell(v);
  return s;
}

// One difference the sweep file asks for, `a` to `b` at grid cell `cell`, over the seeds both
// ran, as a row of Markdown and of JSON.
void write_difference(const SweepSpec& spec, const ConditionResult& a, const ConditionResult& b,
                      size_t cell, std::ostringstream& md, nlohmann::ordered_json& summary) {
  std::vector<double> xa, xb, diff;  // the seeds both ran
  for (const SeedOutcome& sa : a.seeds)
    for (const SeedOutcome& sb : b.seeds)
      if (sa.seed == sb.seed)
        xa.push_back(sa.rate()), xb.push_back(sb.rate()), diff.push_back(sb.rate() - sa.rate());
  if (diff.empty()) return;
  const OverSeeds d = over_seeds(diff);
  const OverSeeds r = ratio_over_seeds(xa, xb);
  std::string mcnemar = "not paired";
  nlohmann::ordered_json pj;
  if (paired(a, b)) {
    const auto [only_a, only_b] = discordant(a, b);
    const double p = mcnemar_exact(only_a, only_b);
    mcnemar = fmt::format("p = {:.3g} ({} / {})", p, only_a, only_b);
    pj = {{"only_from", only_a}, {"only_to", only_b}, {"p", p}};
  }
  const ConditionSpec &ca = *a.condition, &cb = *b.condition;
  std::string paper = "—";
  nlohmann::ordered_json paper_json;
  if (ca.paper > 0 && cb.paper >= 0) {
    paper = fmt::format("{} ({:+.1f} %){}", signed_points(cb.paper - ca.paper),
                        100 * (cb.paper / ca.paper - 1),
                        ca.paper_inferred || cb.paper_inferred ? ", inferred" : "");
    paper_json = {{"difference", cb.paper - ca.paper}, {"relative", cb.paper / ca.paper - 1}};
  }
  const int need = seeds_to_detect(0.10, d.sd);
  md << "| " << markdown_cell(ca.name) << " → " << markdown_cell(cb.name) << cell_name(spec, cell)
     << " | " << signed_points(d.mean) << " | "
     << (std::isfinite(d.lo) ? signed_points(d.lo) + " to " + signed_points(d.hi) : "—") << " | "
     << (std::isfinite(r.mean) ? fmt::format("{:+.1f} %", 100 * (r.mean - 1)) : "—") << " | "
     << (std::isfinite(r.lo)
             ? fmt::format("{:+.1f} to {:+.1f} %", 100 * (r.lo - 1), 100 * (r.hi - 1))
             : "—")
     << " | " << mcnemar << " | " << paper << " | " << (need > 0 ? std::to_string(need) : "—")
     << " |\n";
  nlohmann::ordered_json row{{"from", ca.name}, {"to", cb.name}};
  if (!spec.grid.empty()) row["cell"] = spec.cells[cell].values;
  row.update(nlohmann::ordered_json{
      {"seeds", d.seeds},
      {"difference", d.mean},
      {"difference95", {number_or_null(d.lo), number_or_null(d.hi)}},
      {"difference_sd", number_or_null(d.sd)},
      {"relative", number_or_null(r.mean - 1)},
      {"relative95", {number_or_null(r.lo - 1), number_or_null(r.hi - 1)}},
      {"mcnemar", pj},
      {"paper", paper_json},
      {"seeds_for_10_points", need > 0 ? nlohmann::ordered_json(need) : nlohmann::ordered_json()}});
  summary["comparisons"].push_back(row);
}

// Every pair of conditions that shares seeds and start positions, tested attempt by attempt.
void write_paired(const SweepSpec& spec, const std::vector<ConditionResult>& results,
                  std::ostringstream& md, nlohmann::ordered_json& summary) {
  bool header = false;
  for (size_t i = 0; i < results.size(); ++i)
    for (size_t j = i + 1; j < results.size(); ++j) {
      const ConditionResult &a = results[i], &b = results[j];
      if (a.cell != b.cell || !paired(a, b)) continue;
      if (!header) {
        md << "\n## Paired conditions\n\nConditions run on the same seeds from the same start "
              "positions towards the same targets, compared attempt by attempt (exact "
              "McNemar, two-sided).\n\n| A | B | A − B (points) | only A | only B | p |\n"
              "|---|---|---|---|---|---|\n";
        header = true;
      }
      const auto [only_a, only_b] = discordant(a, b);
      const double p = mcnemar_exact(only_a, only_b);
      md << "| " << markdown_cell(a.condition->name) << cell_name(spec, a.cell) << " | "
         << markdown_cell(b.condition->name) << cell_name(spec, b.cell) << " | "
         << signed_points(double(only_a - only_b) / a.n) << " | " << only_a << " | " << only_b
         << " | " << fmt::format("{:.3g}", p) << " |\n";
      summary["paired"].push_back({{"a", a.condition->name},
                                   {"b", b.condition->name},
                                   {"only_a", only_a},
                                   {"only_b", only_b},
                                   {"p", p}});
    }
}

// The differences the sweep file asks for, and every paired comparison, as Markdown and JSON.
void write_comparisons(const SweepSpec& spec, const std::vector<ConditionResult>& results,
                       std::ostringstream& md, nlohmann::ordered_json& summary) {
  auto find = [&](const std::string& name, size_t cell) -> const ConditionResult* {
    for (const ConditionResult& r : results)
      if (r.condition->name == name && r.cell == cell) return &r;
    return nullptr;
  };
  if (!spec.comparisons.empty()) {
    md << "\n## Differences\n\nTo minus from, in points; intervals over seeds (t on the per-seed "
          "differences); relative: the ratio of the rates minus 1; McNemar (exact, two-sided) "
          "where both ran the same seeds from the same start positions. Seeds for 10 points: "
          "to detect a 10-point difference (5 %, power 80 %) at the measured between-seed "
          "spread of the differences.\n\n"
       << "| from → to | difference | 95 % over seeds | relative | 95 % | McNemar | paper | "
          "seeds for 10 points |\n|---|---|---|---|---|---|---|---|\n";
  }
  for (const Comparison& cmp : spec.comparisons)
    for (size_t cell = 0; cell < spec.cells.size(); ++cell) {
      const ConditionResult *a = find(cmp.from, cell), *b = find(cmp.to, cell);
      if (a && b) write_difference(spec, *a, *b, cell, md, summary);
    }
  write_paired(spec, results, md, summary);
}

// Condition `c` of study `st` at grid cell `cell`: the outcomes of the runs finished, each a
// line of results.csv (`values_csv`: the cell's values). `attempts`: the attempts.csv files
// read so far, by run directory.
ConditionResult read_condition(const std::vector<PlannedRun>& plan, const std::string& out,
                               const StudySpec& st, const ConditionSpec& c, size_t cell,
                               const std::string& values_csv,
                               std::map<std::string, CsvTable>& attempts, std::ostringstream& csv) {
  ConditionResult res;
  res.condition = &c;
  res.cell = cell;
  for (const PlannedRun& r : plan) {
    if (r.study != &st || r.cell != cell || !run_done(r.dir)) continue;
    auto csv_of = attempts.find(r.dir);  // a run's file, read once for all its conditions
    if (csv_of == attempts.end())
      csv_of = attempts.emplace(r.dir, CsvTable::read(r.dir + "/attempts.csv")).first;
    SeedOutcome o = read_outcome(r, c, csv_of->second);
    o.run = r.dir.substr(out.size() + 1);  // plan_sweep: OUT/runs/STUDY[/CELL]/seedN
    csv << st.name << "," << c.name << "," << values_csv << c.phase << "," << r.seed << "," << o.n
        << "," << o.k << "," << fmt::format("{:.4f}", o.rate()) << "\n";
    res.k += o.k;
    res.n += o.n;
    res.seeds.push_back(std::move(o));
  }
  return res;
}

// A condition's line of table.md (`values_md`: its grid cell's values) and its entry in
// sweep.json, with its breakdown (into `by_md`) when it has one.
void write_condition(const SweepSpec& spec, const StudySpec& st, const ConditionResult& res,
                     int seeds, const std::string& values_md, std::ostringstream& md,
                     std::ostringstream& by_md, nlohmann::ordered_json& summary) {
  const ConditionSpec& c = *res.condition;
  const int k = res.k, n = res.n, runs = static_cast<int>(res.seeds.size());
  auto [lo, hi] = wilson_interval(k, n);
  const OverSeeds os = over_seeds(res.rates());
  const double slo = std::max(0.0, os.lo), shi = std::min(1.0, os.hi);
  // The spread a binomial would give each seed's rate, for comparison with the measured.
  double binomial_sd = NAN;
  if (n > 0 && runs > 0) {
    const double p = double(k) / n;
    binomial_sd = std::sqrt(p * (1 - p) / (double(n) / runs));
  }
  std::string per_seed;
  nlohmann::ordered_json per_seed_json = nlohmann::ordered_json::array();
  for (const SeedOutcome& o : res.seeds) {
    per_seed += (per_seed.empty() ? "" : " ") + std::to_string(o.k);
    per_seed_json.push_back(
        {{"seed", o.seed}, {"run", o.run}, {"successes", o.k}, {"attempts", o.n}});
  }
  if (!res.seeds.empty()) per_seed += " of " + std::to_string(res.seeds.front().n);
  nlohmann::ordered_json row{{"study", st.name}, {"condition", c.name}};
  if (!spec.grid.empty()) row["cell"] = spec.cells[res.cell].values;
  row.update(nlohmann::ordered_json{
      {"phase", c.phase},
      {"label", c.label},
      {"successes", k},
      {"attempts", n},
      {"runs", runs},
      {"wilson95", {lo, hi}},
      {"over_seeds95", {number_or_null(slo), number_or_null(shi)}},
      {"seed_sd", number_or_null(os.sd)},
      {"binomial_sd", number_or_null(binomial_sd)},
      {"per_seed", per_seed_json},
      {"paper", c.paper >= 0 ? nlohmann::ordered_json(c.paper) : nlohmann::ordered_json()},
      {"paper_inferred", c.paper_inferred},
      {"paper_note", c.paper_note}});
  if (!c.by.empty()) row["by"] = breakdown(res, markdown_cell(c.name) + " | " + values_md, by_md);
  summary["conditions"].push_back(row);
  std::string kn = fmt::format("{}/{}", k, n);
  if (runs < seeds) kn += fmt::format(" ({} of {} seeds)", runs, seeds);
  md << "| " << markdown_cell(c.name) << " | " << values_md << markdown_cell(c.label) << " | " << kn
     << " | " << (n ? fmt::format("{:.1f} %", 100.0 * k / n) : std::string("—")) << " | "
     << (n ? range(lo, hi) : std::string("—")) << " | " << range(slo, shi) << " | "
     << (per_seed.empty() ? "—" : per_seed) << " | " << paper_cell(c) << " |\n";
}

}  // namespace

void write_sweep_tables(const SweepSpec& spec, const std::string& out, int seeds) {
  std::ostringstream csv, md;
  nlohmann::ordered_json summary{
      {"sweep", spec.name},
      {"seeds", seeds},
      {"first_seed", spec.first_seed},
      {"trajectories", {{"study", spec.trajectory_study}, {"phase", spec.trajectory_phase}}},
      {"pixel_weights", spec.pixel_weight_study},
      {"baseline", spec.baseline_study},
      {"conditions", nlohmann::ordered_json::array()}};
  std::string axes_csv, axes_md_head, axes_md_rule;
  for (const GridAxis& a : spec.grid) {
    axes_csv += csv_field(a.path) + ",";
    axes_md_head += markdown_cell(a.name) + " | ";
    axes_md_rule += "---|";
    summary["grid"].push_back({{"path", a.path}, {"name", a.name}, {"values", a.values}});
  }
  csv << "study,condition," << axes_csv << "phase,seed,attempts,successes,success_rate\n";
  md << "| condition | " << axes_md_head
     << "what | k/n | success | Wilson 95 % | 95 % over seeds | per seed | paper |\n|---|"
     << axes_md_rule << "---|---|---|---|---|---|---|\n";
  const std::vector<PlannedRun> plan = plan_sweep(spec, out, seeds);
  std::vector<ConditionResult> results;
  std::ostringstream by_md;                  // the breakdowns of conditions with `by`
  std::map<std::string, CsvTable> attempts;  // run directory -> its attempts.csv
  for (const StudySpec& st : spec.studies)
    for (const ConditionSpec& c : st.conditions)
      for (size_t cell = 0; cell < spec.cells.size(); ++cell) {
        std::string values_csv, values_md;
        for (const std::string& v : spec.cells[cell].values)
          values_csv += csv_field(v) + ",", values_md += markdown_cell(v) + " | ";
        ConditionResult res = read_condition(plan, out, st, c, cell, values_csv, attempts, csv);
        write_condition(spec, st, res, seeds, values_md, md, by_md, summary);
        results.push_back(std::move(res));
      }
  md << "\nPooled over " << seeds << " seeds per study (" << spec.first_seed << " to "
     << spec.first_seed + static_cast<std::uint64_t>(seeds) - 1
     << "). Wilson: the attempts taken as independent; over seeds: each seed (one trained "
        "network) one replicate, t interval.\n";
  if (!by_md.str().empty()) {
    std::string column;  // the header: the column, or "value" when conditions differ
    for (const ConditionResult& r : results)
      if (!r.condition->by.empty())
        column = column.empty() || column == r.condition->by ? r.condition->by : "value";
    md << "\n| condition | " << axes_md_head << markdown_cell(column)
       << " | k/n | success | 95 % over seeds | per seed |\n|---|" << axes_md_rule
       << "---|---|---|---|---|\n"
       << by_md.str();
  }
  write_comparisons(spec, results, md, summary);
  write_file_atomically(out + "/results.csv", csv.str());
  write_file_atomically(out + "/table.md", md.str());
  write_file_atomically(out + "/sweep.json", summary.dump(2) + "\n");
}

}  // namespace hebbsim
