// The runtime's door to libhebbsim_plot (report/plot.hpp): loaded on the first figure.
#include "module.hpp"
#include "report/plot.hpp"

namespace hebbsim::plot {

void save_figure(const Figure& figure, const std::string& path) {
  using Save = void (*)(const Figure&, const std::string&);
  static const auto save =
      reinterpret_cast<Save>(module_symbol("libhebbsim_plot.so", "hebbsim_save_figure"));
  save(figure, path);
}

}  // namespace hebbsim::plot
