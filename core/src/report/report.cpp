#include "report/report.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "inspect/graph.hpp"
#include "interrupt.hpp"
#include "report/contribution.hpp"
#include "report/csv.hpp"
#include "report/figures.hpp"
#include "run_dir.hpp"
#include "runner.hpp"

namespace fs = std::filesystem;

namespace hebbsim {

namespace {

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

// The Markdown tables hebbsim writes, as HTML.
std::string markdown_table_to_html(const std::string& md) {
  std::ostringstream html;
  std::istringstream in(md);
  std::string line;
  bool in_table = false, header = true;
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) != 0) {
      if (in_table) html << "</table>\n", in_table = false;
      if (!line.empty()) html << "<p>" << html_escape(line) << "</p>\n";
      continue;
    }
    if (line.find("|---") == 0) continue;
    if (!in_table) html << "<table>\n", in_table = true, header = true;
    html << "<tr>";
    // Cells end at '|', but not at an escaped one (markdown_cell writes "\|").
    std::vector<std::string> cells(1);
    for (size_t i = 1; i < line.size(); ++i) {
      if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|')
        cells.back() += line[++i];
      else if (line[i] == '|')
        cells.emplace_back();
      else
        cells.back() += line[i];
    }
    cells.pop_back();  // after the last '|'
    for (std::string cell : cells) {
      size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      cell = a == std::string::npos ? "" : cell.substr(a, b - a + 1);
      html << (header ? "<th>" : "<td>") << html_escape(cell) << (header ? "</th>" : "</td>");
    }
    html << "</tr>\n";
    header = false;
  }
  if (in_table) html << "</table>\n";
  return html.str();
}

// What a report gathers while it draws: the figures drawn, why the others were not, the
// plugins' tables and the results table, all for the staging directory `out`.
struct Draft {
  std::string out;
  std::vector<ReportFigure> figures;
  std::vector<std::string> notes;
  std::vector<std::string> tables;  // what plugins contributed, as HTML
  std::string table_html;

  // Draws what `draw` returns; a figure that fails is a note, not the end of the report.
  template <class Draw>
  void attempt(const std::string& what, const Draw& draw) {
    throw_if_interrupted();
    try {
      for (ReportFigure& f : draw()) figures.push_back(f);
    } catch (const std::exception& e) {
      notes.push_back(what + ": not drawn (" + e.what() + ")");
    }
  }

  // The data flow of a run (graph.dot, written by `hebbsim run`), drawn by Graphviz.
  void graph(const std::string& run) {
    attempt("data flow", [&] {
      if (!fs::exists(run + "/graph.dot")) throw std::runtime_error("no graph.dot in " + run);
      const std::string dot = read_file(run + "/graph.dot", 16 << 20);
      write_graph(out + "/graph.svg", dot);
      write_graph(out + "/graph.png", dot);
      return std::vector<ReportFigure>{
          {"graph",
           "How the plugins are wired: each phase's plugins (plugin, rate), the signals "
           "they publish and read, the shared task signals, the world",
           true}};
    });
  }
};

// The figures of a sweep (sweep.json): its table, Fig. 5, the breakdowns, the grid, and those
// of the runs the sweep file's report: names.
void draw_sweep(const std::string& dir, Draft& d) {
  const std::string& out = d.out;
  auto sweep = read_json_file(dir + "/sweep.json");
  // Every run the tables count is still what it was when it completed.
  for (const auto& c : sweep.value("conditions", nlohmann::json::array()))
    for (const auto& r : c.value("per_seed", nlohmann::json::array()))
      if (r.contains("run") && r["run"].is_string())
        checked_phase_counts(dir + "/" + r["run"].get<std::string>(), true);
  d.table_html = markdown_table_to_html(read_file(dir + "/table.md", 16 << 20));
  d.attempt("Fig. 5", [&] { return std::vector<ReportFigure>{figure_success(sweep, out)}; });
  d.attempt("breakdown", [&] {
    std::vector<ReportFigure> figs;
    if (auto f = figure_breakdown(sweep, out)) figs.push_back(*f);
    return figs;
  });
  d.attempt("start positions", [&] {
    std::vector<ReportFigure> figs;
    if (auto f = figure_starts(starts_of_sweep(sweep, dir), out)) figs.push_back(*f);
    return figs;
  });
  if (sweep.contains("grid"))
    d.attempt("grid", [&] { return std::vector<ReportFigure>{figure_grid(sweep, out)}; });
  const std::string first_seed = "seed" + std::to_string(sweep["first_seed"].get<long long>());
  const std::string tstudy = sweep["trajectories"]["study"].get<std::string>();
  if (!tstudy.empty()) {
    const std::string run = dir + "/runs/" + tstudy + "/" + first_seed;
    const std::string phase = sweep["trajectories"]["phase"].get<std::string>();
    d.graph(run);
    d.attempt("trajectories", [&] { return figures_trajectories(run, phase, out); });
    // The plugins' own figures; the pixel weights those of the study the sweep names.
    std::vector<std::string> except;
    if (!sweep["pixel_weights"].get<std::string>().empty()) except = {kFigurePixelWeights};
    d.attempt("contributed", [&] { return figures_contributed(run, out, d.tables, except); });
    const std::string base = sweep["baseline"].get<std::string>();
    if (!base.empty())
      d.attempt("weight growth", [&] {
        return std::vector<ReportFigure>{
            figure_weight_growth(run, dir + "/runs/" + base + "/" + first_seed, out)};
      });
  }
  const std::string pstudy = sweep["pixel_weights"].get<std::string>();
  if (!pstudy.empty())
    d.attempt("Fig. 15", [&] {
      const std::string run = dir + "/runs/" + pstudy + "/" + first_seed;
      const auto f = figure_contributed(run, kFigurePixelWeights, out);
      if (!f) throw std::runtime_error("no " + std::string(kFigurePixelWeights) + " in " + run);
      return std::vector<ReportFigure>{*f};
    });
}

// The figures of one run: its phases' table, data flow, trajectories, the plugins' figures.
void draw_run(const std::string& dir, Draft& d) {
  const std::string& out = d.out;
  // A run that did not complete, disagrees with itself or changed since is not drawn.
  checked_phase_counts(dir, true);
  auto summary = read_json_file(dir + "/summary.json");
  std::ostringstream md;
  md << "| phase | k/n | success | Wilson 95 % |\n|---|---|---|---|\n";
  std::string test_phase;
  for (const auto& p : summary["phases"]) {
    md << fmt::format("| {} | {}/{} | {:.1f} % | {:.1f}–{:.1f} % |\n", p["name"].get<std::string>(),
                      p["successes"].get<int>(), p["attempts"].get<int>(),
                      100 * p["success_rate"].get<double>(), 100 * p["wilson95"][0].get<double>(),
                      100 * p["wilson95"][1].get<double>());
    test_phase = p["name"].get<std::string>();  // the last phase: usually the test
  }
  d.table_html = markdown_table_to_html(md.str());
  d.graph(dir);
  d.attempt("trajectories", [&] { return figures_trajectories(dir, test_phase, out); });
  d.attempt("contributed", [&] { return figures_contributed(dir, out, d.tables); });
  d.attempt("start positions", [&] {
    std::vector<ReportFigure> figs;
    if (auto f = figure_starts(starts_of_run(summary, dir), out)) figs.push_back(*f);
    return figs;
  });
}

// index.html: the results table, every figure with its caption, the plugins' tables, and
// what was not drawn.
std::string index_html(const std::string& dir, const Draft& d) {
  std::ostringstream html;
  html << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>hebbsim report</title>\n"
       << "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto}img{max-width:100%;"
       << "border:1px solid #ddd}table{border-collapse:collapse}td,th{border:1px solid "
          "#bbb;padding:4px 8px}"
       << "figure{margin:2em "
          "0}.beside{display:flex;gap:1em;align-items:flex-start}</style></"
          "head><body>\n<h1>hebbsim report</h1>\n<p>"
       << html_escape(dir) << "</p>\n<h2>Results</h2>\n"
       << d.table_html << "\n";
  for (const ReportFigure& f : d.figures)
    html << "<figure><div class=\"beside\"><img src=\"" << f.file << ".png\" alt=\""
         << html_escape(f.caption) << "\">" << f.beside << "</div><figcaption>"
         << html_escape(f.caption)
         << (f.has_svg ? " (<a href=\"" + f.file + ".svg\">SVG</a>)" : std::string())
         << "</figcaption></figure>\n";
  if (!d.tables.empty()) {
    html << "<h2>The plugins' tables</h2>\n";
    for (const std::string& t : d.tables) html << t << "\n";
  }
  if (!d.notes.empty()) {
    html << "<h2>Not drawn</h2><ul>";
    for (const auto& n : d.notes) html << "<li>" << html_escape(n) << "</li>";
    html << "</ul>\n";
  }
  html << "</body></html>\n";
  return html.str();
}

}  // namespace

std::vector<ReportFigure> write_report(const std::string& dir) {
  // Drawn into report.partial/, put in place as report/ when whole.
  StagedOutput report(dir + "/report", true);
  Draft d;
  d.out = report.staging();
  fs::remove_all(d.out);
  fs::create_directories(d.out);
  if (fs::exists(dir + "/sweep.json"))
    draw_sweep(dir, d);
  else if (fs::exists(dir + "/summary.json") || fs::exists(dir + "/status.json"))
    draw_run(dir, d);
  else
    throw std::runtime_error(dir + " holds neither a sweep (sweep.json) nor a run (summary.json)");
  if (const auto following = following_runs(dir); !following.empty())
    d.attempt("following",
              [&] { return std::vector<ReportFigure>{figure_following(following, d.out)}; });
  const std::string html = index_html(dir, d);
  throw_if_interrupted();
  write_file_atomically(d.out + "/index.html", html);
  report.commit();
  return d.figures;
}

}  // namespace hebbsim
