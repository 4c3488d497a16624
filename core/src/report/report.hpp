// `hebbsim report DIR`: figures (PNG and SVG) and an index.html, from a sweep's output
// directory (sweep.json, runs/...) or from one run's (summary.json, attempts.csv, ...).
#pragma once

#include <string>
#include <vector>

namespace hebbsim {

struct ReportFigure {
  std::string file;  // path relative to the report directory, without extension
  std::string caption;
  bool has_svg = true;   // false for copied raster images (eye-view visualisations)
  std::string beside{};  // HTML shown beside the figure (e.g. its numbers as a table)
};

// Writes DIR/report/*.png, *.svg and DIR/report/index.html; returns what it drew.
// Figures whose data is missing are skipped with a note in the page.
std::vector<ReportFigure> write_report(const std::string& dir);

}  // namespace hebbsim
