// The figures over a sweep's conditions: Fig. 5 and the breakdowns (see figures.hpp).
#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>

#include "report/figures.hpp"
#include "report/plot.hpp"

namespace hebbsim {

ReportFigure figure_success(const nlohmann::json& sweep, const std::string& out) {
  plot::Figure f;
  f.width = 1800, f.height = 620;
  plot::Panel p;
  p.title = "Success per condition, with Wilson (black) and over-seed (grey) 95 % intervals";
  p.ylabel = "success (%)";
  p.ymin = 0, p.ymax = 104;  // a bar at 100 % still shows its top
  p.legend = true;
  p.legend_outside = true;
  int x = 1;
  auto number = [](const nlohmann::json& v) { return v.is_number() ? v.get<double>() : -1.0; };
  for (const auto& c : sweep["conditions"]) {
    const int n = c["attempts"].get<int>(), k = c["successes"].get<int>();
    plot::Bar b;
    b.x = x;
    b.height = n ? 100.0 * k / n : 0;
    b.lo = 100 * c["wilson95"][0].get<double>(), b.hi = 100 * c["wilson95"][1].get<double>();
    if (c.contains("over_seeds95") && number(c["over_seeds95"][0]) >= 0)
      b.lo2 = 100 * number(c["over_seeds95"][0]), b.hi2 = 100 * number(c["over_seeds95"][1]);
    b.colour = plot::Cyan;
    p.bars.push_back(b);
    if (c.contains("per_seed")) {
      const auto& seeds = c["per_seed"];
      for (size_t i = 0; i < seeds.size(); ++i) {
        const int sn = seeds[i]["attempts"].get<int>();
        if (sn == 0) continue;
        // Spread across the bar's left half, so that equal rates stay visible.
        const double dx = seeds.size() > 1 ? 0.16 * double(i) / double(seeds.size() - 1) : 0;
        p.markers.push_back({x - 0.24 + dx, 100.0 * seeds[i]["successes"].get<int>() / sn,
                             plot::Black, "each seed", "●", 0.6});
      }
    }
    if (!c["paper"].is_null()) {
      const bool inferred = c.value("paper_inferred", false);
      p.markers.push_back({double(x), 100 * c["paper"].get<double>(), plot::Red,
                           inferred ? "paper, inferred" : "paper", inferred ? "◇" : "◆", 1.6});
    }
    std::string name = c["condition"].get<std::string>();
    if (name.rfind("condition", 0) == 0) name = name.substr(9);
    std::replace(name.begin(), name.end(), '_', ' ');
    if (c.contains("cell"))  // a grid sweep: which point
      for (const auto& v : c["cell"]) name += " " + v.get<std::string>();
    p.xticks.push_back(name);
    ++x;
  }
  p.xmin = 0.3, p.xmax = x - 0.3;
  f.panels.push_back(p);
  plot::save_figure(f, out + "/fig05_success");
  return {"fig05_success",
          "Fig. 5: success rate per condition, pooled over seeds; black: Wilson 95 % (attempts as "
          "independent), grey: 95 % over seeds (each seed's trained network one replicate), dots: "
          "each seed's rate; the paper's figures as diamonds where it gives them, open where "
          "inferred from its text (conditions 2 and 4)"};
}

namespace {

// The breakdown's colours: the same value in the same colour on every panel.
class ValueColours {
 public:
  int of(const std::string& value) {
    static const int colours[] = {plot::Red,    plot::Blue, plot::Green, plot::Orange,
                                  plot::Purple, plot::Cyan, plot::Grey};
    return colour_of_.emplace(value, colours[colour_of_.size() % std::size(colours)]).first->second;
  }

 private:
  std::map<std::string, int> colour_of_;
};

// A group's (or a condition's) success in %, NaN without attempts.
double success_percent(const nlohmann::json& g) {
  const int n = g["attempts"].get<int>();
  return n ? 100.0 * g["successes"].get<int>() / n : NAN;
}

// A study of one condition: a bar per value of `column`, with its interval over seeds.
void breakdown_bars(plot::Panel& p, const nlohmann::json& condition, const std::string& column,
                    ValueColours& colours) {
  for (const auto& g : condition["by"]["groups"]) {
    plot::Bar b;
    b.x = double(p.xticks.size() + 1);
    b.height = success_percent(g);
    const auto& ci = g["over_seeds95"];
    if (ci[0].is_number()) b.lo = 100 * ci[0].get<double>(), b.hi = 100 * ci[1].get<double>();
    b.colour = colours.of(g["value"].get<std::string>());
    p.bars.push_back(b);
    p.xticks.push_back(g["value"].get<std::string>());
  }
  p.xmax = p.xticks.size() + 0.5;
  p.xlabel = column + ", over-seed 95 % intervals";
}

// A study of several conditions: a line per value of `column` over the conditions in order,
// and a thick one for all values together.
void breakdown_lines(plot::Panel& p, const std::vector<const nlohmann::json*>& conds,
                     const std::string& column, ValueColours& colours) {
  // The names without what they share (predictive_1, predictive_2: 1, 2).
  std::string prefix = (*conds[0])["condition"].get<std::string>();
  for (const auto* c : conds) {
    const std::string name = (*c)["condition"].get<std::string>();
    size_t i = 0;
    while (i < prefix.size() && i < name.size() && prefix[i] == name[i]) ++i;
    prefix.resize(i);
  }
  for (const auto* c : conds)
    p.xticks.push_back((*c)["condition"].get<std::string>().substr(prefix.size()));
  p.xlabel = "condition " + prefix + "…";
  std::map<std::string, plot::Line> lines;
  std::vector<std::string> order;
  plot::Line all;
  all.width = 3, all.label = "all " + column + "s";
  for (size_t i = 0; i < conds.size(); ++i) {
    const auto& c = *conds[i];
    all.x.push_back(double(i + 1));
    all.y.push_back(success_percent(c));
    for (const auto& g : c["by"]["groups"]) {
      const std::string v = g["value"].get<std::string>();
      if (!lines.count(v)) order.push_back(v);
      plot::Line& l = lines[v];
      l.label = v, l.colour = colours.of(v);
      l.x.push_back(double(i + 1));
      l.y.push_back(success_percent(g));
      p.markers.push_back({double(i + 1), success_percent(g), l.colour, "", "●", 0.8});
    }
  }
  for (const std::string& v : order) p.lines.push_back(lines[v]);
  p.lines.push_back(all);
}

}  // namespace

std::optional<ReportFigure> figure_breakdown(const nlohmann::json& sweep, const std::string& out) {
  std::vector<std::string> studies;  // in the sweep's order
  std::map<std::string, std::vector<const nlohmann::json*>> of_study;
  std::string column;
  for (const auto& c : sweep["conditions"]) {
    if (!c.contains("by")) continue;
    std::string study = c["study"].get<std::string>();  // and its grid cell: one panel each
    if (c.contains("cell"))
      for (const auto& v : c["cell"]) study += " " + v.get<std::string>();
    if (!of_study.count(study)) studies.push_back(study);
    of_study[study].push_back(&c);
    column = c["by"]["column"].get<std::string>();
  }
  if (studies.empty()) return std::nullopt;
  ValueColours colours;
  plot::Figure f;
  f.columns = static_cast<int>(std::min<size_t>(2, studies.size()));
  f.rows = static_cast<int>((studies.size() + f.columns - 1) / f.columns);
  f.width = 900 * f.columns, f.height = 620 * f.rows;
  for (const std::string& study : studies) {
    const auto& conds = of_study[study];
    plot::Panel p;
    p.title = study;
    p.ylabel = "success (%)";
    p.ymin = 0, p.ymax = 105;
    p.xmin = 0.5, p.xmax = conds.size() + 2.2;  // the legend stands right of the data
    p.legend = true;
    if (conds.size() == 1)
      breakdown_bars(p, *conds[0], column, colours);
    else
      breakdown_lines(p, conds, column, colours);
    f.panels.push_back(p);
  }
  plot::save_figure(f, out + "/breakdown_" + column);
  return ReportFigure{"breakdown_" + column,
                      "Success per " + column +
                          " over each study's conditions in order (pooled "
                          "over seeds; thick: all " +
                          column +
                          "s together), and bars with 95 % "
                          "intervals over seeds for a study of one condition"};
}

}  // namespace hebbsim
