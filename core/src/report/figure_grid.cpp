// The heat map of a grid sweep (see figures.hpp).
#include <fmt/format.h>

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

// A grid sweep's outcomes pooled over seeds (and the axes after the second).
struct Grid {
  nlohmann::json xaxis, yaxis;          // yaxis: null with one axis
  std::vector<std::string> conditions;  // in table order
  std::vector<std::string> xticks, yticks;
  // (condition, y, x) -> pooled counts; y is the second axis' value index, or 0.
  std::map<std::tuple<std::string, size_t, size_t>, Counts> counts;
  bool two() const { return !yaxis.is_null(); }
  size_t nx() const { return xticks.size(); }
  size_t ny() const { return two() ? yticks.size() : 1; }
  Counts at(const std::string& condition, size_t y, size_t x) const {
    auto it = counts.find({condition, y, x});
    return it == counts.end() ? Counts{} : it->second;
  }
};

size_t index_of(const nlohmann::json& values, const nlohmann::json& v) {
  for (size_t i = 0; i < values.size(); ++i)
    if (values[i] == v) return i;
  throw std::runtime_error("sweep.json: grid value " + v.dump() + " not on its axis");
}

Grid read_grid(const nlohmann::json& sweep) {
  const auto& axes = sweep.at("grid");
  Grid g;
  g.xaxis = axes.at(0);
  if (axes.size() > 1) g.yaxis = axes.at(1);
  for (const auto& v : g.xaxis.at("values")) g.xticks.push_back(v.get<std::string>());
  if (g.two())
    for (const auto& v : g.yaxis.at("values")) g.yticks.push_back(v.get<std::string>());
  for (const auto& c : sweep.at("conditions")) {
    const std::string name = c.at("condition").get<std::string>();
    if (std::find(g.conditions.begin(), g.conditions.end(), name) == g.conditions.end())
      g.conditions.push_back(name);
    const size_t x = index_of(g.xaxis.at("values"), c.at("cell").at(0));
    const size_t y = g.two() ? index_of(g.yaxis.at("values"), c.at("cell").at(1)) : 0;
    Counts& n = g.counts[{name, y, x}];
    n.k += c.at("successes").get<int>();
    n.n += c.at("attempts").get<int>();
  }
  return g;
}

// A rate as a person reads it: 72.5 %, not 72 %.
std::string percent(double rate) { return fmt::format("{:.1f} %", 100 * rate); }

// Two axes: one condition's heat map, rows the second axis' values, with a colour bar; in
// each cell its rate, Wilson 95 % interval and k/n.
plot::Panel heat_panel(const Grid& g, const std::string& condition) {
  plot::Panel p;
  p.title = condition;
  p.xlabel = g.xaxis.at("name").get<std::string>();
  p.ylabel = g.yaxis.at("name").get<std::string>();
  p.xticks = g.xticks;
  p.yticks = g.yticks;
  p.heat.sequential = true;
  p.heat.zmin = 0, p.heat.zmax = 1;
  p.heat.colour_bar = "success (%)";
  p.heat.colour_bar_scale = 100;
  p.heat.xmin = 0.5, p.heat.xmax = static_cast<double>(g.nx()) + 0.5;
  p.heat.ymin = 0.5, p.heat.ymax = static_cast<double>(g.ny()) + 0.5;
  p.heat.z.assign(g.ny(), std::vector<double>(g.nx()));
  for (size_t y = 0; y < g.ny(); ++y)
    for (size_t x = 0; x < g.nx(); ++x) {
      const Counts c = g.at(condition, y, x);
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
}

// One axis: each condition's rate as a point with its Wilson 95 % interval (a heat map of
// one row per condition shows near-identical blues and no interval).
plot::Panel points_panel(const Grid& g) {
  const std::string name = g.xaxis.at("name").get<std::string>();
  plot::Panel p;
  p.title = "Success over " + name + ", with Wilson 95 % intervals";
  p.xlabel = name;
  p.ylabel = "success (%)";
  p.xticks = g.xticks;
  p.xmin = 0.5, p.xmax = static_cast<double>(g.nx()) + 0.5;
  p.ymin = 0, p.ymax = 104;
  p.legend = true;
  p.legend_outside = true;
  const int colours[] = {plot::Blue,   plot::Red,  plot::Green, plot::Orange,
                         plot::Purple, plot::Cyan, plot::Grey,  plot::Black};
  const size_t n = g.conditions.size();
  const double spread = 0.5 / static_cast<double>(n + 1);  // side by side at each value
  for (size_t i = 0; i < n; ++i) {
    const int colour = colours[i % std::size(colours)];
    const double dx = spread * (static_cast<double>(i) - static_cast<double>(n - 1) / 2.0);
    plot::Line joined{{}, {}, colour, 1, 0.8, ""};
    for (size_t x = 0; x < g.nx(); ++x) {
      const Counts c = g.at(g.conditions[i], 0, x);
      if (!c.n) continue;
      const auto [lo, hi] = wilson_interval(c.k, c.n);
      const double at = static_cast<double>(x + 1) + dx, rate = 100.0 * c.k / c.n;
      p.intervals.push_back({at, rate, 100 * lo, 100 * hi, colour, g.conditions[i]});
      joined.x.push_back(at), joined.y.push_back(rate);
    }
    p.lines.push_back(std::move(joined));
  }
  return p;
}

std::string cell_html(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '<' ? "&lt;" : c == '&' ? "&amp;" : std::string(1, c);
  return "<td>" + out + "</td>";
}

// Every cell's counts, rate and interval, beside the figure.
std::string grid_table(const Grid& g) {
  std::ostringstream table;
  table << "<table><tr><th>condition</th><th>" << g.xaxis.at("name").get<std::string>() << "</th>"
        << (g.two() ? "<th>" + g.yaxis.at("name").get<std::string>() + "</th>" : "")
        << "<th>k/n</th><th>success</th><th>Wilson 95 %</th></tr>\n";
  for (const std::string& c : g.conditions)
    for (size_t y = 0; y < g.ny(); ++y)
      for (size_t x = 0; x < g.nx(); ++x) {
        const Counts n = g.at(c, y, x);
        const auto [lo, hi] = wilson_interval(n.k, n.n);
        table << "<tr>" << cell_html(c) << cell_html(g.xticks[x])
              << (g.two() ? cell_html(g.yticks[y]) : "")
              << cell_html(fmt::format("{}/{}", n.k, n.n))
              << cell_html(n.n ? percent(static_cast<double>(n.k) / n.n) : "—")
              << cell_html(n.n ? fmt::format("{:.1f}–{:.1f} %", 100 * lo, 100 * hi) : "—")
              << "</tr>\n";
      }
  table << "</table>";
  return table.str();
}

}  // namespace

ReportFigure figure_grid(const nlohmann::json& sweep, const std::string& out) {
  const Grid g = read_grid(sweep);
  plot::Figure f;
  if (g.two()) {
    for (const std::string& c : g.conditions) f.panels.push_back(heat_panel(g, c));
    f.columns = static_cast<int>(std::min<size_t>(f.panels.size(), 3));
    f.rows = static_cast<int>((f.panels.size() + 2) / 3);
    f.width = (160 * static_cast<int>(g.nx()) + 380) * f.columns;
    f.height = (110 * static_cast<int>(g.ny()) + 230) * f.rows;
  } else {
    f.panels.push_back(points_panel(g));
    f.width = 140 * static_cast<int>(g.nx()) + 700;
    f.height = 600;
  }
  plot::save_figure(f, out + "/grid_success");
  std::string caption = "Success per grid cell, pooled over the seeds";
  if (sweep.at("grid").size() > 2) caption += " and the axes after the second";
  caption += g.two() ? ": the rate in each cell, its Wilson 95 % interval and k/n below it"
                     : ": the rate of each condition with its Wilson 95 % interval";
  ReportFigure fig{"grid_success", caption};
  fig.beside = grid_table(g);
  return fig;
}

}  // namespace hebbsim
