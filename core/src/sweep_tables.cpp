// results.csv, table.md and sweep.json: pooled from the run directories alone, so they
// are the same bytes however many ranks ran the sweep, and in whatever order.
#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "runner.hpp"
#include "stats.hpp"
#include "sweep.hpp"

namespace hebbsim {

namespace {

// A CSV field: quoted when it holds a comma or a quote (grid values may be lists).
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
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
    axes_md_head += a.name + " | ";
    axes_md_rule += "---|";
    summary["grid"].push_back({{"path", a.path}, {"name", a.name}, {"values", a.values}});
  }
  csv << "study,condition," << axes_csv << "phase,seed,attempts,successes,success_rate\n";
  md << "| condition | " << axes_md_head << "what | k/n | success | Wilson 95 % | paper |\n|---|"
     << axes_md_rule << "---|---|---|---|---|\n";
  const std::vector<PlannedRun> plan = plan_sweep(spec, out, seeds);
  for (const StudySpec& st : spec.studies) {
    for (const ConditionSpec& c : st.conditions) {
      for (size_t cell = 0; cell < spec.cells.size(); ++cell) {
        const GridCell& g = spec.cells[cell];
        std::string values_csv, values_md;
        for (const std::string& v : g.values)
          values_csv += csv_field(v) + ",", values_md += v + " | ";
        int k = 0, n = 0, runs = 0;
        for (const PlannedRun& r : plan) {
          if (r.study != &st || r.cell != cell || !run_done(r.dir)) continue;
          auto [ks, ns] = phase_counts(r.dir, c.phase);
          csv << st.name << "," << c.name << "," << values_csv << c.phase << "," << r.seed << ","
              << ns << "," << ks << "," << fmt::format("{:.4f}", ns ? double(ks) / ns : 0.0)
              << "\n";
          k += ks;
          n += ns;
          ++runs;
        }
        auto [lo, hi] = wilson_interval(k, n);
        nlohmann::ordered_json row{{"study", st.name}, {"condition", c.name}};
        if (!spec.grid.empty()) row["cell"] = g.values;
        row.update(nlohmann::ordered_json{
            {"phase", c.phase},
            {"label", c.label},
            {"successes", k},
            {"attempts", n},
            {"runs", runs},
            {"wilson95", {lo, hi}},
            {"paper", c.paper >= 0 ? nlohmann::ordered_json(c.paper) : nlohmann::ordered_json()},
            {"paper_note", c.paper_note}});
        summary["conditions"].push_back(row);
        std::string paper =
            c.paper >= 0 ? fmt::format("{:.1f} %", 100 * c.paper) : std::string("—");
        if (!c.paper_note.empty())
          paper = c.paper >= 0 ? paper + " (" + c.paper_note + ")" : c.paper_note;
        std::string kn = fmt::format("{}/{}", k, n);
        if (runs < seeds) kn += fmt::format(" ({} of {} seeds)", runs, seeds);
        md << "| " << c.name << " | " << values_md << c.label << " | " << kn << " | "
           << (n ? fmt::format("{:.1f} %", 100.0 * k / n) : std::string("—")) << " | "
           << (n ? fmt::format("{:.1f}–{:.1f} %", 100 * lo, 100 * hi) : std::string("—")) << " | "
           << paper << " |\n";
      }
    }
  }
  md << "\nPooled over " << seeds << " seeds per study (" << spec.first_seed << " to "
     << spec.first_seed + static_cast<std::uint64_t>(seeds) - 1 << ").\n";
  write_file_atomically(out + "/results.csv", csv.str());
  write_file_atomically(out + "/table.md", md.str());
  write_file_atomically(out + "/sweep.json", summary.dump(2) + "\n");
}

}  // namespace hebbsim
