// What a plugin contributes to the report: figures and tables as plain data, which hebbsim
// draws (PLplot) beside its own. A plugin hands them over with Context::add_figure and
// add_table, from what it holds (a network its weights, the pixel counters their views);
// the run keeps them (OUT/figures/NAME.json) and `hebbsim report` draws every one it finds
// without knowing the plugin or its files.
#pragma once

#include <string>
#include <vector>

namespace hebbsim {

// The report's palette.
enum FigureColour { kBlack = 1, kRed, kCyan, kGreen, kGrey, kOrange, kPurple, kBlue, kLightGrey };

struct FigureLine {
  std::vector<double> x, y;
  std::string label;  // shown in the legend when not empty
  int colour = kBlack;
  int style = 1;  // 1 solid, 2 dashed, ...
  double width = 1;
};

// z[row][col]: rows along y, columns along x; the cells cover [xmin, xmax] x [ymin, ymax].
// Blue (negative) through white to red (positive), saturating at [zmin, zmax] (equal: the
// data's range).
struct FigureHeat {
  std::vector<std::vector<double>> z;
  double xmin = 0, xmax = 1, ymin = 0, ymax = 1, zmin = 0, zmax = 0;
};

struct FigurePanel {
  std::string title, xlabel, ylabel;
  std::vector<FigureLine> lines;
  FigureHeat heat;  // drawn when z is not empty
  bool legend = false;
};

struct Figure {
  std::string name;  // a file name stem, unique in the run, e.g. "fig09_weights_delay_first"
  std::string caption;
  int width = 900, height = 600;  // pixels
  int columns = 1, rows = 1;
  std::vector<FigurePanel> panels;  // row by row
  // Or pictures this plugin saved (Context::save_image), shown as they are, one per panel.
  std::vector<std::string> images;
};

struct ReportTable {
  std::string name, caption;  // as a figure's
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

// Figures a sweep's `report:` keys ask for by name (hebbsim sweep files): `pixel_weights:
// STUDY` shows that study's kFigurePixelWeights, `baseline: STUDY` its kFigureMeanWeights
// beside the trajectories study's.
inline constexpr const char* kFigurePixelWeights = "fig15_pixel_weights";
inline constexpr const char* kFigureMeanWeights = "fig11_mean_weights";

}  // namespace hebbsim
