// The network's figures for the report: see weight_figures.hpp.
#include "weight_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "format.hpp"

namespace hebbsim::networks {

namespace {

const Population* population(const std::vector<Population>& of, const std::string& signal,
                             const std::string& channel) {
  for (const Population& p : of)
    if ((signal.empty() || p.signal == signal) && p.channel == channel) return &p;
  return nullptr;
}

// One heat map: the weights from the neurons of `from` at delay block `k` to `to`'s.
FigurePanel weight_panel(const NetworkLayout& layout, const WeightBuffer& w, int stride,
                         const Population& from, int k, const Population& to,
                         const std::string& unit) {
  FigurePanel p;
  p.title = from.channel;
  p.xlabel = from.channel + " (" + unit + ")";
  p.ylabel = to.channel + " velocity (deg/s)";
  const int rows = from.code.neurons(), cols = to.code.neurons();
  p.heat.z.assign(static_cast<size_t>(cols), std::vector<double>(static_cast<size_t>(rows)));
  for (int y = 0; y < cols; ++y)
    for (int x = 0; x < rows; ++x) {
      const size_t j = static_cast<size_t>(k * layout.block + from.offset + x);
      p.heat.z[y][x] = w[j * stride + to.offset + y];
    }
  auto cell = [](const PopulationCode& c) { return c.neurons() > 1 ? c.spacing() : 1.0; };
  p.heat.xmin = from.code.centre(0) - cell(from.code) / 2;
  p.heat.xmax = from.code.centre(rows - 1) + cell(from.code) / 2;
  p.heat.ymin = to.code.centre(0) - cell(to.code) / 2;
  p.heat.ymax = to.code.centre(cols - 1) + cell(to.code) / 2;
  return p;
}

void share_scale(std::vector<FigurePanel>& panels) {
  std::vector<double> magnitudes;
  for (const auto& p : panels)
    for (const auto& row : p.heat.z)
      for (double v : row)
        if (v != 0) magnitudes.push_back(std::abs(v));
  double m = 1e-12;
  if (!magnitudes.empty()) {
    auto at =
        magnitudes.begin() + static_cast<long>(0.99 * static_cast<double>(magnitudes.size() - 1));
    std::nth_element(magnitudes.begin(), at, magnitudes.end());
    m = std::max(m, *at);
  }
  for (auto& p : panels) p.heat.zmin = -m, p.heat.zmax = m;
}

}  // namespace

std::vector<Figure> weight_figures(const NetworkLayout& layout, const NetworkParams& params,
                                   const WeightBuffer& w, int stride) {
  std::vector<Figure> made;
  const Population* joint = population(layout.joints, "", params.figure_joint);
  if (joint && !params.inputs.empty()) {
    const std::string& input = params.inputs.front();
    const int last = static_cast<int>(params.delays_s.size()) - 1;
    for (int k : {0, last}) {
      Figure f;
      f.name = k == 0 ? "fig09_weights_delay_first" : "fig10_weights_delay_last";
      f.columns = 4;
      for (const Population& p : layout.sensors)
        if (p.signal == input)
          f.panels.push_back(weight_panel(layout, w, stride, p, k, *joint, "deg"));
      if (f.panels.empty() || f.panels.size() > 12) break;  // not channels one can look at each
      f.rows = static_cast<int>((f.panels.size() + 3) / 4);
      f.width = 1600, f.height = 375 * f.rows;
      share_scale(f.panels);
      f.caption = "Fig. " + std::string(k == 0 ? "9" : "10") + ": learned weights from the " +
                  input + " to the " + joint->channel + " velocity at delay " +
                  number(params.delays_s[static_cast<size_t>(k)]) +
                  " s (red positive, blue negative; one scale, saturated at the 99th "
                  "percentile)";
      made.push_back(std::move(f));
      if (last == 0) break;
    }
  }
  // The red counters with the largest weights to the pixel figure's joint, shortest delay.
  const Population* roll = population(layout.joints, "", params.pixel_figure_joint);
  std::vector<std::pair<double, const Population*>> red;
  if (roll)
    for (const Population& p : layout.sensors) {
      if (p.channel.rfind("red", 0) != 0) continue;
      double strength = 0;
      for (int n = 0; n < p.code.neurons(); ++n)
        for (int y = 0; y < roll->code.neurons(); ++y)
          strength += std::abs(w[static_cast<size_t>(p.offset + n) * stride + roll->offset + y]);
      red.emplace_back(-strength, &p);
    }
  if (red.size() >= 2) {
    std::stable_sort(red.begin(), red.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    Figure f;
    f.name = kFigurePixelWeights;
    f.columns = 2, f.width = 1200, f.height = 500;
    for (int i = 0; i < 2; ++i)
      f.panels.push_back(weight_panel(layout, w, stride, *red[i].second, 0, *roll, "px"));
    share_scale(f.panels);
    f.caption =
        "Fig. 15: weights from the two red pixel counters with the strongest weights to "
        "the " +
        roll->channel + " velocity (delay " + number(params.delays_s.front()) + " s)";
    made.push_back(std::move(f));
  }
  return made;
}

Figure mean_weight_figure(const NetworkParams& params,
                          const std::vector<std::pair<double, std::vector<double>>>& rows) {
  Figure f;
  f.name = kFigureMeanWeights;
  f.caption = "Fig. 11-12: development of the mean weight, one line per delay";
  FigurePanel p;
  p.title = "Mean weight per delay over the time the network learned";
  p.xlabel = "learning time (s)";
  p.ylabel = "mean weight";
  p.legend = true;
  const int colours[] = {kRed, kGreen, kBlue, kOrange, kPurple};
  // At most about 1000 points a line: more do not show.
  const size_t every = std::max<size_t>(1, rows.size() / 1000);
  for (size_t d = 0; d < params.delays_s.size(); ++d) {
    FigureLine l;
    for (size_t r = 0; r < rows.size(); r += every)
      l.x.push_back(rows[r].first), l.y.push_back(rows[r].second[d]);
    if (!rows.empty() && (rows.size() - 1) % every != 0)
      l.x.push_back(rows.back().first), l.y.push_back(rows.back().second[d]);
    l.colour = colours[d % 5];
    l.label = number(params.delays_s[d]) + " s";
    p.lines.push_back(std::move(l));
  }
  f.panels.push_back(std::move(p));
  f.width = 1000, f.height = 700;
  return f;
}

}  // namespace hebbsim::networks
