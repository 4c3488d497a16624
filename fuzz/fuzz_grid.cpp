// The grid expander (grid.hpp): a sweep file's `grid:` map, expanded, and its first cells'
// --set assignments applied to an experiment (base.yaml) as every run of the sweep does.
#include <hebbsim/config.hpp>

#include "fuzz_common.hpp"
#include "grid.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto p = hebbsim::fuzz::parts(data, size, 2);
  const std::string base = hebbsim::fuzz::put("base.yaml", p[1]);
  try {
    const hebbsim::Node grid = hebbsim::parse_yaml_string(p[0], "sweep.yaml");
    const hebbsim::Grid g = hebbsim::expand_grid(grid);
    for (size_t c = 0; c < g.cells.size() && c < 8; ++c)
      (void)hebbsim::load_experiment(base, g.cells[c].sets).to_yaml();
  } catch (const hebbsim::ConfigError&) {
  }
  return 0;
}
