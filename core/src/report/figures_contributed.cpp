// The figures and tables plugins contributed to a run, in the report (see figures.hpp).
#include <filesystem>
#include <hebbsim/files.hpp>
#include <stdexcept>

#include "report/contribution.hpp"
#include "report/figures.hpp"

namespace fs = std::filesystem;

namespace hebbsim {

namespace {

constexpr std::size_t kMaxImageBytes = std::size_t(256) << 20;  // a PNG a plugin saved

// One contributed figure drawn (or its pictures copied) into `out`.
std::vector<ReportFigure> draw(const Figure& f, const std::string& run, const std::string& out) {
  std::vector<ReportFigure> made;
  if (f.images.empty()) {
    plot::save_figure(to_plot(f), out + "/" + f.name);
    made.push_back({f.name, f.caption});
    return made;
  }
  for (size_t i = 0; i < f.images.size(); ++i) {
    const std::string name = f.name + "_" + std::to_string(i + 1);
    const std::string from = run + "/" + f.images[i];
    write_file_atomically(out + "/" + name + ".png", read_file(from, kMaxImageBytes));
    made.push_back({name, f.caption + " (" + f.images[i] + ")", false});
  }
  return made;
}

}  // namespace

std::vector<ReportFigure> figures_contributed(const std::string& run, const std::string& out,
                                              std::vector<std::string>& tables,
                                              const std::vector<std::string>& except) {
  const Contributions c = read_contributions(run);
  std::vector<ReportFigure> made;
  for (const Figure& f : c.figures) {
    if (std::find(except.begin(), except.end(), f.name) != except.end()) continue;
    for (ReportFigure& r : draw(f, run, out)) made.push_back(std::move(r));
  }
  for (const ReportTable& t : c.tables)
    tables.push_back("<h3>" + t.caption + "</h3>\n" + table_html(t));
  return made;
}

std::optional<ReportFigure> figure_contributed(const std::string& run, const std::string& name,
                                               const std::string& out) {
  const Contributions c = read_contributions(run);
  const Figure* f = c.figure(name);
  if (!f) return std::nullopt;
  return draw(*f, run, out).front();
}

ReportFigure figure_weight_growth(const std::string& predictive_run,
                                  const std::string& baseline_run, const std::string& out) {
  plot::Figure f;
  f.columns = 2, f.width = 1400, f.height = 550;
  for (const std::string& run : {predictive_run, baseline_run}) {
    const Contributions c = read_contributions(run);
    const Figure* means = c.figure(kFigureMeanWeights);
    if (!means || means->panels.empty())
      throw std::runtime_error("no " + std::string(kFigureMeanWeights) + " figure in " + run);
    plot::Figure one = to_plot(*means);
    one.panels.front().title = fs::path(run).parent_path().filename().string() + ": mean weight";
    one.panels.front().legend = f.panels.empty();  // the same delays in the same colours
    f.panels.push_back(one.panels.front());
  }
  plot::save_figure(f, out + "/fig_weight_growth");
  return {"fig_weight_growth",
          "Predictive against plain Hebbian learning on the same demonstrations, the mean weight "
          "per delay over the learning time: the prediction term bounds the growth of the "
          "weights (note the scales)"};
}

}  // namespace hebbsim
