// The figures and tables plugins contribute to the report (hebbsim/figure.hpp), as the run
// keeps them: OUT/figures/NAME.json ({"figure": ...} or {"table": ...}), read back by
// `hebbsim report`, which draws them with the report's own figures.
#pragma once

#include <hebbsim/figure.hpp>
#include <optional>
#include <string>
#include <vector>

#include "report/plot.hpp"

namespace hebbsim {

// Write a contribution into `run_dir`/figures (whole or not at all).
void save_contribution(const std::string& run_dir, const Figure& figure);
void save_contribution(const std::string& run_dir, const ReportTable& table);

struct Contributions {
  std::vector<Figure> figures;  // by name
  std::vector<ReportTable> tables;
  const Figure* figure(const std::string& name) const;
};
// Every contribution of a run (none when it has no figures/ folder). Throws
// std::runtime_error naming the file for one it cannot read.
Contributions read_contributions(const std::string& run_dir);

// The PLplot figure of a contributed one.
plot::Figure to_plot(const Figure& figure);
// The HTML of a contributed table.
std::string table_html(const ReportTable& table);

}  // namespace hebbsim
