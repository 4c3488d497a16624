// libhebbsim_plot: see report/plot.hpp.
#include "report/plot.hpp"

#include <plplot/plstream.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <utility>

namespace hebbsim::plot {

namespace {

void set_palette(plstream& pls) {
  const int rgb[][3] = {{255, 255, 255}, {0, 0, 0},       {200, 30, 30}, {0, 160, 200},
                        {30, 150, 60},   {128, 128, 128}, {230, 130, 0}, {130, 60, 160},
                        {40, 80, 200},   {210, 210, 210}};
  pls.scmap0n(16);
  for (int i = 0; i < 10; ++i) pls.scol0(i, rgb[i][0], rgb[i][1], rgb[i][2]);
  pls.scmap1n(256);
}

// Colour map 1 for heat maps: blue (negative) - white - red (positive), or for rates
// white (low) - blue (high).
void set_heat_colours(plstream& pls, bool sequential) {
  if (sequential) {
    PLFLT pos[] = {0.0, 1.0}, r[] = {1.0, 0.1}, g[] = {1.0, 0.25}, b[] = {1.0, 0.6};
    pls.scmap1l(true, 2, pos, r, g, b, nullptr);
    return;
  }
  PLFLT pos[] = {0.0, 0.5, 1.0}, r[] = {0.15, 1.0, 0.75}, g[] = {0.3, 1.0, 0.1},
        b[] = {0.75, 1.0, 0.1};
  pls.scmap1l(true, 3, pos, r, g, b, nullptr);
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  void finish(double given_lo, double given_hi, double pad) {
    if (!std::isfinite(lo)) lo = 0, hi = 1;
    if (hi - lo < 1e-12) lo -= 0.5, hi += 0.5;
    double margin = (hi - lo) * pad;
    lo -= margin, hi += margin;
    if (!std::isnan(given_lo)) lo = given_lo;
    if (!std::isnan(given_hi)) hi = given_hi;
  }
};

bool blank(const Panel& p) {
  return p.title.empty() && p.lines.empty() && p.bars.empty() && p.markers.empty() &&
         p.intervals.empty() && p.heat.z.empty() && p.texts.empty();
}

// The data's extent, or the panel's given limits.
std::pair<Range, Range> extent(const Panel& p) {
  Range x, y;
  for (const Line& l : p.lines) {
    for (double v : l.x) x.add(v);
    for (double v : l.y) y.add(v);
  }
  for (const Bar& b : p.bars) {
    x.add(b.x - p.bar_width), x.add(b.x + p.bar_width);
    y.add(0), y.add(b.height), y.add(b.hi);
  }
  for (const Marker& m : p.markers) x.add(m.x), y.add(m.y);
  for (const Interval& i : p.intervals) x.add(i.x), y.add(i.lo), y.add(i.hi);
  if (!p.heat.z.empty())
    x.add(p.heat.xmin), x.add(p.heat.xmax), y.add(p.heat.ymin), y.add(p.heat.ymax);
  for (double v : p.vlines) x.add(v);
  const double pad = p.heat.z.empty() ? 0.04 : 0.0;
  x.finish(p.xmin, p.xmax, p.bars.empty() ? pad : 0.0);
  y.finish(p.ymin, p.ymax, pad);
  return {x, y};
}

// The axes' box in the panel (normalised subpage coordinates): room on the left for category
// names, on the right for a colour bar or a legend outside; else PLplot's standard box.
struct Box {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  bool standard = false;  // vsta(): from the character height
};

Box axes_box(const Panel& p) {
  const double right = !p.heat.colour_bar.empty() ? 0.8 : p.legend_outside ? 0.74 : 0.95;
  if (!p.yticks.empty()) return {0.2, std::min(right, 0.95), 0.18, 0.8};  // the title above
  if (right < 0.95) return {0.08, right, 0.15, 0.82};  // the title above, at vsta()'s height
  return {0, 1, 0, 1, true};
}

void viewport(plstream& pls, const Box& b) {
  if (b.standard)
    pls.vsta();
  else
    pls.vpor(b.x0, b.x1, b.y0, b.y1);
}

// The colours' range: zmin..zmax, or where they are equal, from the data: a sequential map
// its finite values' min..max (a flat one 2 wide about its value), a diverging one
// symmetric about zero (white is zero).
std::pair<double, double> heat_range(const Heatmap& h) {
  if (h.zmin != h.zmax) return {h.zmin, h.zmax};
  if (h.sequential) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& row : h.z)
      for (double v : row)
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    if (!(lo < hi)) lo = std::isfinite(lo) ? lo - 1 : 0, hi = lo + 2;
    return {lo, hi};
  }
  double m = 0;
  for (const auto& row : h.z)
    for (double v : row) m = std::max(m, std::abs(v));
  return {-std::max(m, 1e-12), std::max(m, 1e-12)};
}

void draw_heat(plstream& pls, const Heatmap& h) {
  const size_t rows = h.z.size(), cols = h.z[0].size();
  std::vector<std::vector<PLFLT>> data(cols, std::vector<PLFLT>(rows));  // PLplot wants [x][y]
  const auto [zmin, zmax] = heat_range(h);
  for (size_t r = 0; r < rows; ++r)
    for (size_t c = 0; c < cols; ++c) data[c][r] = std::clamp(h.z[r][c], zmin, zmax);  // saturate
  std::vector<const PLFLT*> ptrs;
  for (const auto& col : data) ptrs.push_back(col.data());
  set_heat_colours(pls, h.sequential);
  if (h.sequential) {  // few cells: each a filled box (imagefr samples at corners)
    const double dx = (h.xmax - h.xmin) / cols, dy = (h.ymax - h.ymin) / rows;
    for (size_t r = 0; r < rows; ++r)
      for (size_t c = 0; c < cols; ++c) {
        if (std::isnan(h.z[r][c])) continue;  // no value: the cell is left blank
        const double x0 = h.xmin + dx * c, y0 = h.ymin + dy * r;
        PLFLT bx[] = {x0, x0, x0 + dx, x0 + dx}, by[] = {y0, y0 + dy, y0 + dy, y0};
        pls.col1((data[c][r] - zmin) / (zmax - zmin));
        pls.fill(4, bx, by);
      }
  } else {
    // imagefr, not image: image rescales colours to each panel's own data range.
    pls.imagefr(ptrs.data(), static_cast<PLINT>(cols), static_cast<PLINT>(rows), h.xmin, h.xmax,
                h.ymin, h.ymax, zmin, zmax, zmin, zmax, nullptr, nullptr);
  }
}

// The colour bar of a heat map, right of the axes: the map's colours over [zmin, zmax] in
// 100 steps, with its axis and label. Drawn here, not with plcolorbar, which (PLplot 5.15)
// draws nothing outside a figure's first panel.
void draw_colour_bar(plstream& pls, const Heatmap& h, const Box& axes) {
  const auto [zmin, zmax] = heat_range(h);
  pls.vpor(axes.x1 + 0.03, axes.x1 + 0.055, axes.y0, axes.y1);
  pls.wind(0, 1, h.colour_bar_scale * zmin, h.colour_bar_scale * zmax);
  const int steps = 100;
  for (int i = 0; i < steps; ++i) {
    const double lo = zmin + (zmax - zmin) * i / steps;
    const double hi = zmin + (zmax - zmin) * (i + 1) / steps;
    PLFLT bx[] = {0, 0, 1, 1};
    PLFLT by[] = {h.colour_bar_scale * lo, h.colour_bar_scale * hi, h.colour_bar_scale * hi,
                  h.colour_bar_scale * lo};
    pls.col1((i + 0.5) / steps);
    pls.fill(4, bx, by);
  }
  pls.col0(Black);
  pls.box("bc", 0, 0, "bcmstv", 0, 0);
  pls.mtex("r", 3.6, 0.5, 0.5, h.colour_bar.c_str());
}

void draw_bars(plstream& pls, const Panel& p) {
  for (const Bar& b : p.bars) {
    PLFLT bx[] = {b.x - p.bar_width / 2, b.x - p.bar_width / 2, b.x + p.bar_width / 2,
                  b.x + p.bar_width / 2};
    PLFLT by[] = {0, b.height, b.height, 0};
    pls.col0(b.colour);
    pls.fill(4, bx, by);
    auto interval = [&](double x, double lo, double hi, double cap, int colour, double width) {
      pls.col0(colour);
      pls.width(width);
      pls.join(x, lo, x, hi);
      pls.join(x - cap, lo, x + cap, lo);
      pls.join(x - cap, hi, x + cap, hi);
    };
    if (b.lo <= b.hi) interval(b.x, b.lo, b.hi, 0.1, Black, 1.5);
    if (b.lo2 <= b.hi2) interval(b.x + 0.18, b.lo2, b.hi2, 0.06, Grey, 2.5);
  }
  for (const Interval& i : p.intervals) {
    pls.col0(i.colour);
    pls.width(2.0);
    pls.join(i.x, i.lo, i.x, i.hi);
    pls.join(i.x - 0.06, i.lo, i.x + 0.06, i.lo);
    pls.join(i.x - 0.06, i.hi, i.x + 0.06, i.hi);
    PLFLT mx = i.x, my = i.y;
    pls.string(1, &mx, &my, i.symbol);
  }
  pls.width(1.0);
}

void draw_lines_and_marks(plstream& pls, const Panel& p, const Range& y) {
  for (double v : p.vlines) {
    pls.col0(Grey);
    pls.width(2.0);
    pls.lsty(1);
    pls.join(v, y.lo, v, y.hi);
  }
  for (const Line& l : p.lines) {
    if (l.x.size() < 2) continue;
    pls.col0(l.colour);
    pls.lsty(l.style);
    pls.width(l.width);
    pls.line(static_cast<PLINT>(l.x.size()), l.x.data(), l.y.data());
  }
  pls.lsty(1);
  pls.width(1.0);
  for (const Marker& m : p.markers) {
    pls.col0(m.colour);
    PLFLT mx = m.x, my = m.y;
    pls.schr(0, m.scale);
    pls.string(1, &mx, &my, m.symbol);
    pls.schr(0, 1.0);
  }
  for (const Text& t : p.texts) {
    pls.col0(t.colour);
    pls.schr(0, t.scale);
    pls.ptex(t.x, t.y, 1, 0, 0.5, t.text.c_str());
  }
  pls.schr(0, 1.0);
}

void draw_axes(plstream& pls, const Panel& p, const Range& x, const Range& y) {
  pls.col0(Black);
  if (!p.yticks.empty()) {
    pls.box(p.xticks.empty() ? "bcnst" : "bc", 0, 0, "bc", 0, 0);
    for (size_t i = 0; i < p.yticks.size(); ++i)
      pls.mtex("lv", 0.8, (static_cast<double>(i + 1) - y.lo) / (y.hi - y.lo), 1.0,
               p.yticks[i].c_str());
  }
  if (!p.xticks.empty()) {
    pls.box("bc", 0, 0, p.yticks.empty() ? "bcnstgv" : "bc", 0, 0);
    const bool stagger =
        p.xticks.size() > 6 && std::any_of(p.xticks.begin(), p.xticks.end(),
                                           [](const std::string& t) { return t.size() > 3; });
    for (size_t i = 0; i < p.xticks.size(); ++i) {
      const double disp = stagger && i % 2 ? 2.6 : 1.2;  // long labels on two rows, smaller
      pls.schr(0, stagger ? 0.75 : 1.0);
      pls.mtex("b", disp, (static_cast<double>(i + 1) - x.lo) / (x.hi - x.lo), 0.5,
               p.xticks[i].c_str());
    }
    pls.schr(0, 1.0);
  } else if (p.yticks.empty()) {
    pls.box("bcnst", p.xtick, 0, "bcnstv", 0, 0);
  }
  pls.lab(p.xlabel.c_str(), p.ylabel.c_str(), "");
  pls.mtex("t", 3.4, 0.5, 0.5, p.title.c_str());  // above the axis' exponent label
}

// One legend entry per label, lines first, then markers and points.
void draw_legend(plstream& pls, const Panel& p) {
  std::vector<PLINT> opts, colours, styles, symbol_colours, symbol_numbers;
  std::vector<PLFLT> widths, scales;
  std::vector<std::string> texts;
  std::vector<const char*> symbols;
  auto seen = [&](const std::string& label) {
    return label.empty() || std::find(texts.begin(), texts.end(), label) != texts.end();
  };
  auto symbol = [&](const std::string& label, int colour, double scale, const char* sym) {
    texts.push_back(label);
    opts.push_back(PL_LEGEND_SYMBOL);
    colours.push_back(0), styles.push_back(1), widths.push_back(1);
    symbol_colours.push_back(colour), symbol_numbers.push_back(1), scales.push_back(scale);
    symbols.push_back(sym);
  };
  for (const Line& l : p.lines) {
    if (seen(l.label)) continue;
    texts.push_back(l.label);
    opts.push_back(PL_LEGEND_LINE);
    colours.push_back(l.colour), styles.push_back(l.style), widths.push_back(l.width);
    symbol_colours.push_back(0), symbol_numbers.push_back(0), scales.push_back(0),
        symbols.push_back("");
  }
  for (const Marker& m : p.markers)
    if (!seen(m.label)) symbol(m.label, m.colour, 0.75 * m.scale, m.symbol);
  for (const Interval& i : p.intervals)
    if (!seen(i.label)) symbol(i.label, i.colour, 1.0, i.symbol);
  if (texts.empty()) return;
  std::vector<const char*> ctexts;
  for (const auto& t : texts) ctexts.push_back(t.c_str());
  std::vector<PLINT> text_colours(texts.size(), Black);
  PLFLT w = 0, h = 0;
  const PLINT n = static_cast<PLINT>(texts.size());
  // Outside: right of the axes, centred (TOP | RIGHT outside is above the corner).
  const PLINT where = p.legend_outside ? PL_POSITION_RIGHT | PL_POSITION_OUTSIDE
                                       : PL_POSITION_TOP | PL_POSITION_RIGHT | PL_POSITION_INSIDE;
  pls.legend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, where, 0.02, 0.02, 0.08,
             Background, Black, 1, 0, 0, n, opts.data(), 1.0, 0.8, 1.8, 0.0, text_colours.data(),
             ctexts.data(), nullptr, nullptr, nullptr, nullptr, colours.data(), styles.data(),
             widths.data(), symbol_colours.data(), scales.data(), symbol_numbers.data(),
             symbols.data());
}

void draw_panel(plstream& pls, const Panel& p) {
  pls.adv(0);
  if (blank(p)) return;  // a cell left empty in a grid of panels
  const Box axes = axes_box(p);
  viewport(pls, axes);
  const auto [x, y] = extent(p);
  pls.wind(x.lo, x.hi, y.lo, y.hi);
  if (!p.heat.z.empty()) draw_heat(pls, p.heat);
  draw_bars(pls, p);
  draw_lines_and_marks(pls, p, y);
  draw_axes(pls, p, x, y);
  if (p.legend) draw_legend(pls, p);
  if (!p.heat.z.empty() && !p.heat.colour_bar.empty()) draw_colour_bar(pls, p.heat, axes);
}

void render(const Figure& f, const std::string& device, const std::string& file) {
  auto pls = std::make_unique<plstream>();
  pls->sdev(device.c_str());
  pls->sfnam(file.c_str());
  pls->spage(0, 0, f.width, f.height, 0, 0);
  set_palette(*pls);
  pls->ssub(f.columns, f.rows);
  pls->init();
  pls->sfont(PL_FCI_SANS, -1, -1);
  if (f.columns * f.rows > 2) pls->schr(0, 0.8);  // small panels: smaller text
  for (const Panel& p : f.panels) draw_panel(*pls, p);
  pls.reset();  // the destructor finishes the file
  if (!std::filesystem::exists(file)) throw std::runtime_error("PLplot did not write " + file);
}

}  // namespace

}  // namespace hebbsim::plot

extern "C" __attribute__((visibility("default"))) void hebbsim_save_figure(
    const hebbsim::plot::Figure& figure, const std::string& path) {
  using namespace hebbsim::plot;
  render(figure, "pngcairo", path + ".png");
  render(figure, "svg", path + ".svg");
}
