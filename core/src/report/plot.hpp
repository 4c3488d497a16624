// Declarative figures drawn with PLplot: describe panels (lines, bars with intervals,
// markers, heat maps), then save_figure() renders them to PNG (cairo) and SVG.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace hebbsim::plot {

// Palette indices (PLplot colour map 0).
enum Colour { Background = 0, Black, Red, Cyan, Green, Grey, Orange, Purple, Blue, LightGrey };

struct Line {
  std::vector<double> x, y;
  int colour = Black;
  int style = 1;  // 1 solid, 2 dashed, ...
  double width = 1.0;
  std::string label;  // shown in the legend when not empty
};

struct Bar {
  double x = 0, height = 0;
  double lo = -1, hi = -1;    // interval; drawn when lo <= hi
  double lo2 = -1, hi2 = -1;  // a second interval, drawn beside the first (grey, dashed)
  int colour = Blue;
};

struct Marker {
  double x = 0, y = 0;
  int colour = Red;
  std::string label;  // legend entry (the first marker with a label names them all)
  const char* symbol = "◆";
  double scale = 1.6;
};

struct Heatmap {
  std::vector<std::vector<double>> z;  // z[row][col]: row along y, col along x
  double xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  double zmin = 0, zmax = 0;    // equal: from the data (see heat_range in plot.cpp)
  bool sequential = false;      // white (zmin) to blue (zmax), for rates; else blue-white-red
  std::string colour_bar;       // when not empty: a colour bar right of the map, with this label
  double colour_bar_scale = 1;  // the bar's numbers are z times this (100: a rate in %)
};

// A value with its interval: a marker and an error bar.
struct Interval {
  double x = 0, y = 0, lo = 0, hi = 0;
  int colour = Black;
  std::string label;  // legend entry (the first point with a label names them all)
  const char* symbol = "●";
};

struct Text {
  double x = 0, y = 0;  // centre, in data coordinates
  std::string text;
  int colour = Black;
  double scale = 1.0;
};

struct Panel {
  std::string title, xlabel, ylabel;
  double xmin = std::numeric_limits<double>::quiet_NaN(), xmax = xmin, ymin = xmin,
         ymax = xmin;  // NaN: from data
  std::vector<Line> lines;
  std::vector<Bar> bars;
  double bar_width = 0.6;
  double xtick = 0;                 // spacing of the numbered x ticks; 0: PLplot's choice
  std::vector<std::string> xticks;  // labels at x = 1, 2, ... (bar charts, categories)
  std::vector<std::string> yticks;  // labels at y = 1, 2, ... (heat maps of categories)
  std::vector<Marker> markers;
  std::vector<Interval> intervals;
  std::vector<double> vlines;  // grey vertical lines, e.g. the takeover time
  Heatmap heat;
  std::vector<Text> texts;  // drawn last, e.g. the value in each cell of a heat map
  bool legend = false;
  bool legend_outside = false;  // right of the axes (which leave it the room), not over the data
};

struct Figure {
  int width = 1000, height = 700;
  int columns = 1, rows = 1;
  std::vector<Panel> panels;  // row by row
};

// Writes PATH.png and PATH.svg. Throws when PLplot cannot write them. PLplot (and the
// fonts, shapes and triangulation libraries it pulls in) is in libhebbsim_plot, loaded on
// the first figure (module.hpp).
void save_figure(const Figure& figure, const std::string& path);

}  // namespace hebbsim::plot
