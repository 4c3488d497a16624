// The heat map of a grid sweep (see figures.hpp).
#include <fmt/format.h>

#include <map>
#include <sstream>

#include "report/figures.hpp"
#include "report/plot.hpp"
#include "stats.hpp"

namespace hebbsim {

namespace {

struct Counts {
  int k = 0, n = 0;
};

std::string cell_html(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '<' ? "&lt;" : c == '&' ? "&amp;" : std::string(1, c);
  return "<td>" + out + "</td>";
}

}  // namespace

ReportFigure figure_grid(const nlohmann::json& sweep, const std::string& out) {
  const auto& grid = sweep.at("grid");
  const auto& xaxis = grid.at(0);
  const bool two = grid.size() > 1;
  std::vector<std::string> conditions;  // in table order
  // (condition, y, x) -> pooled counts; y is the second axis' value index, or 0.
  std::map<std::tuple<std::string, size_t, size_t>, Counts> counts;
  auto index_of = [](const nlohmann::json& values, const nlohmann::json& v) {
    for (size_t i = 0; i < values.size(); ++i)
      if (values[i] == v) return i;
    throw std::runtime_error("sweep.json: grid value " + v.dump() + " not on its axis");
  };
  for (const auto& c : sweep.at("conditions")) {
    const std::string name = c.at("condition").get<std::string>();
    if (std::find(conditions.begin(), conditions.end(), name) == conditions.end())
      conditions.push_back(name);
    const size_t x = index_of(xaxis.at("values"), c.at("cell").at(0));
    const size_t y = two ? index_of(grid.at(1).at("values"), c.at("cell").at(1)) : 0;
    Counts& n = counts[{name, y, x}];
    n.k += c.at("successes").get<int>();
    n.n += c.at("attempts").get<int>();
  }
  const size_t nx = xaxis.at("values").size(), ny = two ? grid.at(1).at("values").size() : 1;
  std::vector<std::string> xticks;
  for (const auto& v : xaxis.at("values")) xticks.push_back(v.get<std::string>());

  // One panel: rows are the second axis' values, or (one axis) the conditions.
  auto panel = [&](const std::string& title, const std::vector<std::string>& rows,
                   const std::function<Counts(size_t, size_t)>& at) {
    plot::Panel p;
    p.title = title;
    p.xlabel = xaxis.at("name").get<std::string>();
    p.ylabel = two ? grid.at(1).at("name").get<std::string>() : "";
    p.xticks = xticks;
    p.yticks = rows;
    p.heat.sequential = true;
    p.heat.zmin = 0, p.heat.zmax = 1;
    p.heat.xmin = 0.5, p.heat.xmax = static_cast<double>(nx) + 0.5;
    p.heat.ymin = 0.5, p.heat.ymax = static_cast<double>(rows.size()) + 0.5;
    p.heat.z.assign(rows.size(), std::vector<double>(nx));
    for (size_t y = 0; y < rows.size(); ++y)
      for (size_t x = 0; x < nx; ++x) {
        const Counts c = at(y, x);
        const double rate = c.n ? static_cast<double>(c.k) / c.n : 0;
        p.heat.z[y][x] = rate;
        const int colour = rate > 0.55 ? plot::Background : plot::Black;
        const double cx = static_cast<double>(x + 1), cy = static_cast<double>(y + 1);
        p.texts.push_back(
            {cx, cy + 0.08, c.n ? fmt::format("{:.0f} %", 100 * rate) : "—", colour, 1.3});
        p.texts.push_back({cx, cy - 0.18, fmt::format("{}/{}", c.k, c.n), colour, 0.8});
      }
    p.xmin = p.heat.xmin, p.xmax = p.heat.xmax, p.ymin = p.heat.ymin, p.ymax = p.heat.ymax;
    return p;
  };
  plot::Figure f;
  if (two) {
    std::vector<std::string> rows;
    for (const auto& v : grid.at(1).at("values")) rows.push_back(v.get<std::string>());
    for (const std::string& c : conditions)
      f.panels.push_back(panel(c, rows, [&](size_t y, size_t x) { return counts[{c, y, x}]; }));
  } else {
    f.panels.push_back(panel("success over " + xaxis.at("name").get<std::string>(), conditions,
                             [&](size_t y, size_t x) {
                               return counts[{conditions[y], 0, x}];
                             }));
  }
  f.columns = static_cast<int>(std::min<size_t>(f.panels.size(), 3));
  f.rows = static_cast<int>((f.panels.size() + 2) / 3);
  f.width = 160 * static_cast<int>(nx) * f.columns + 260 * f.columns;
  f.height =
      (two ? 110 * static_cast<int>(ny) : 110 * static_cast<int>(conditions.size())) * f.rows +
      230 * f.rows;
  plot::save_figure(f, out + "/grid_success");

  std::ostringstream table;
  table << "<table><tr><th>condition</th><th>" << xaxis.at("name").get<std::string>() << "</th>"
        << (two ? "<th>" + grid.at(1).at("name").get<std::string>() + "</th>" : "")
        << "<th>k/n</th><th>success</th><th>Wilson 95 %</th></tr>\n";
  for (const std::string& c : conditions)
    for (size_t y = 0; y < ny; ++y)
      for (size_t x = 0; x < nx; ++x) {
        const Counts n = counts[{c, y, x}];
        const auto [lo, hi] = wilson_interval(n.k, n.n);
        table << "<tr>" << cell_html(c) << cell_html(xticks[x])
              << (two ? cell_html(grid.at(1).at("values").at(y).get<std::string>()) : "")
              << cell_html(fmt::format("{}/{}", n.k, n.n))
              << cell_html(n.n ? fmt::format("{:.1f} %", 100.0 * n.k / n.n) : "—")
              << cell_html(n.n ? fmt::format("{:.1f}–{:.1f} %", 100 * lo, 100 * hi) : "—")
              << "</tr>\n";
      }
  table << "</table>";
  std::string caption = "Success per grid cell, pooled over the seeds";
  if (grid.size() > 2) caption += " and the axes after the second";
  caption += ": the rate in each cell, k/n below it; Wilson 95 % intervals in the table";
  ReportFigure fig{"grid_success", caption};
  fig.beside = table.str();
  return fig;
}

}  // namespace hebbsim
