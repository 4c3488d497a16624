// The heat map of a grid sweep (see figures.hpp).
#include <fmt/format.h>

#include <functional>
#include <iterator>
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

// A rate as a person reads it: 72.5 %, not 72 %.
std::string percent(double rate) { return fmt::format("{:.1f} %", 100 * rate); }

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

  // Two axes: one heat map per condition, rows the second axis' values, with a colour bar;
  // each cell its rate, Wilson 95 % interval and k/n.
  auto heat_panel = [&](const std::string& title, const std::vector<std::string>& rows,
                        const std::function<Counts(size_t, size_t)>& at) {
    plot::Panel p;
    p.title = title;
    p.xlabel = xaxis.at("name").get<std::string>();
    p.ylabel = grid.at(1).at("name").get<std::string>();
    p.xticks = xticks;
    p.yticks = rows;
    p.heat.sequential = true;
    p.heat.zmin = 0, p.heat.zmax = 1;
    p.heat.colour_bar = "success (%)";
    p.heat.colour_bar_scale = 100;
    p.heat.xmin = 0.5, p.heat.xmax = static_cast<double>(nx) + 0.5;
    p.heat.ymin = 0.5, p.heat.ymax = static_cast<double>(rows.size()) + 0.5;
    p.heat.z.assign(rows.size(), std::vector<double>(nx));
    for (size_t y = 0; y < rows.size(); ++y)
      for (size_t x = 0; x < nx; ++x) {
        const Counts c = at(y, x);
        const double rate = c.n ? static_cast<double>(c.k) / c.n : 0;
        const auto [lo, hi] = wilson_interval(c.k, c.n);
        p.heat.z[y][x] = rate;
        const int colour = rate > 0.55 ? plot::Background : plot::Black;
        const double cx = static_cast<double>(x + 1), cy = static_cast<double>(y + 1);
        p.texts.push_back({cx, cy + 0.14, c.n ? percent(rate) : "—", colour, 1.2});
        if (c.n)
          p.texts.push_back(
              {cx, cy - 0.08, fmt::format("{:.0f}–{:.0f} %", 100 * lo, 100 * hi), colour, 0.75});
        p.texts.push_back({cx, cy - 0.28, fmt::format("{}/{}", c.k, c.n), colour, 0.75});
      }
    p.xmin = p.heat.xmin, p.xmax = p.heat.xmax, p.ymin = p.heat.ymin, p.ymax = p.heat.ymax;
    return p;
  };
  // One axis: the rate of each condition as a point with its Wilson 95 % interval (a heat
  // map of one row per condition shows near-identical blues and no interval).
  auto points_panel = [&] {
    const std::string name = xaxis.at("name").get<std::string>();
    plot::Panel p;
    p.title = "Success over " + name + ", with Wilson 95 % intervals";
    p.xlabel = name;
    p.ylabel = "success (%)";
    p.xticks = xticks;
    p.xmin = 0.5, p.xmax = static_cast<double>(nx) + 0.5;
    p.ymin = 0, p.ymax = 104;
    p.legend = true;
    p.legend_outside = true;
    const int colours[] = {plot::Blue,   plot::Red,  plot::Green, plot::Orange,
                           plot::Purple, plot::Cyan, plot::Grey,  plot::Black};
    const double spread = 0.5 / static_cast<double>(conditions.size() + 1);
    for (size_t i = 0; i < conditions.size(); ++i) {
      const int colour = colours[i % std::size(colours)];
      const double dx = spread * (static_cast<double>(i) - (conditions.size() - 1) / 2.0);
      plot::Line joined{{}, {}, colour, 1, 0.8, ""};
      for (size_t x = 0; x < nx; ++x) {
        const Counts c = counts[{conditions[i], 0, x}];
        if (!c.n) continue;
        const auto [lo, hi] = wilson_interval(c.k, c.n);
        const double at = static_cast<double>(x + 1) + dx, rate = 100.0 * c.k / c.n;
        p.intervals.push_back({at, rate, 100 * lo, 100 * hi, colour, conditions[i]});
        joined.x.push_back(at), joined.y.push_back(rate);
      }
      p.lines.push_back(std::move(joined));
    }
    return p;
  };
  plot::Figure f;
  if (two) {
    std::vector<std::string> rows;
    for (const auto& v : grid.at(1).at("values")) rows.push_back(v.get<std::string>());
    for (const std::string& c : conditions)
      f.panels.push_back(heat_panel(c, rows, [&](size_t y, size_t x) {
        return counts[{c, y, x}];
      }));
    f.columns = static_cast<int>(std::min<size_t>(f.panels.size(), 3));
    f.rows = static_cast<int>((f.panels.size() + 2) / 3);
    f.width = (160 * static_cast<int>(nx) + 380) * f.columns;
    f.height = (110 * static_cast<int>(ny) + 230) * f.rows;
  } else {
    f.panels.push_back(points_panel());
    f.width = 140 * static_cast<int>(nx) + 700;
    f.height = 600;
  }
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
              << cell_html(n.n ? percent(static_cast<double>(n.k) / n.n) : "—")
              << cell_html(n.n ? fmt::format("{:.1f}–{:.1f} %", 100 * lo, 100 * hi) : "—")
              << "</tr>\n";
      }
  table << "</table>";
  std::string caption = "Success per grid cell, pooled over the seeds";
  if (grid.size() > 2) caption += " and the axes after the second";
  caption += two ? ": the rate in each cell, its Wilson 95 % interval and k/n below it"
                 : ": the rate of each condition with its Wilson 95 % interval";
  ReportFigure fig{"grid_success", caption};
  fig.beside = table.str();
  return fig;
}

}  // namespace hebbsim
