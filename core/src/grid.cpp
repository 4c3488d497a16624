// A sweep's grid: --set paths and the values each takes, crossed into cells (first axis
// slowest). All of it is checked before anything is expanded (the number of cells, the
// paths), so that a grid is a located error, never a hang or cells labelled with values
// they did not run.
#include "grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <set>

namespace hebbsim {

namespace {

// A grid value as --set takes it and the tables show it: one line of YAML.
std::string one_line_yaml(const Node& value) {
  std::string yaml = value.to_yaml();
  while (!yaml.empty() && yaml.back() == '\n') yaml.pop_back();
  if (yaml.find('\n') != std::string::npos)
    throw ConfigError(value.where(), "a grid value must be a scalar or a list of scalars");
  return yaml;
}

// A value in a directory name: letters, digits and ._- kept, separators as '_'.
std::string dir_part(const std::string& value) {
  std::string out;
  for (char c : value) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-')
      out += c;
    else if (c == ',' || c == ':')
      out += '_';
  }
  return out;
}

// Checked whole before anything is expanded: the cell count, and paths that would label
// cells with values they did not run.
void check_axes(const Node& grid) {
  std::uint64_t cells = 1;
  for (const auto& [path, values] : grid.entries()) {
    const Location at = grid.key_where(path);
    if (!values.is_sequence() || values.items().empty())
      throw ConfigError(values.where(), "grid '" + path + "' must be a non-empty list of values");
    cells *= values.items().size();
    if (cells > kMaxGridCells)
      throw ConfigError(at, fmt::format("the grid has more than {} cells (up to '{}'): split it "
                                        "into several sweeps",
                                        kMaxGridCells, path));
    if (path.empty() || path.size() > 1024 ||
        path.find_first_not_of(
            "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-") !=
            std::string::npos ||
        path.front() == '.' || path.back() == '.' || path.find("..") != std::string::npos)
      throw ConfigError(at, "grid '" + path +
                                "': a --set path is keys of letters, digits, '_' "
                                "and '-' joined by '.'");
    if (path == "seed")
      throw ConfigError(at,
                        "grid 'seed': every run sets its own seed (seeds:, first_seed:, "
                        "--seeds), so its cells would be identical runs labelled as different");
    for (const auto& [other, v] : grid.entries()) {
      if (&other == &path) break;
      if (path.rfind(other + ".", 0) == 0 || other.rfind(path + ".", 0) == 0)
        throw ConfigError(at, "grid '" + path + "' overlaps grid '" + other + "' (" +
                                  grid.key_where(other).str() +
                                  "): one would overwrite the other, and cells would be "
                                  "labelled with values they did not run");
    }
  }
}

// Every cell's directory name fits a file name, and no two cells share one.
void check_cell_dirs(const Node& grid, const std::vector<GridCell>& cells) {
  std::set<std::string> dirs;
  for (const GridCell& c : cells) {
    if (c.dir.size() > 255)
      throw ConfigError(grid.where(), "a grid cell's directory name would be " +
                                          std::to_string(c.dir.size()) +
                                          " bytes, more than a file name may have (255): '" +
                                          c.dir.substr(0, 60) + "...'");
    if (!dirs.insert(c.dir).second)
      throw ConfigError(grid.where(), "two grid points share the directory name '" + c.dir + "'");
  }
}

}  // namespace

Grid expand_grid(const Node& grid) {
  Grid out;
  std::vector<GridAxis>& axes = out.axes;
  std::vector<std::vector<SetOrigin>>& origins = out.origins;
  if (!grid.is_map() || grid.entries().empty())
    throw ConfigError(grid.where(), "grid must be a map of --set path to a list of values");
  check_axes(grid);
  std::vector<std::vector<SetOrigin>> axis_sets;
  for (const auto& [path, values] : grid.entries()) {
    GridAxis axis;
    axis.path = path;
    axis.name = path.substr(path.rfind('.') + 1);
    std::vector<SetOrigin> sets;
    for (const Node& v : values.items()) {
      axis.values.push_back(one_line_yaml(v));
      // A wrong path fails on the first value already: report it at the path.
      sets.push_back(
          {path + "=" + axis.values.back(), sets.empty() ? grid.key_where(path) : v.where()});
    }
    axes.push_back(axis);
    axis_sets.push_back(sets);
  }
  for (GridAxis& a : axes)
    if (std::count_if(axes.begin(), axes.end(),
                      [&](const GridAxis& b) { return b.name == a.name; }) > 1)
      a.name = a.path;
  out.cells = {GridCell{}};
  origins = {{}};
  for (size_t a = 0; a < axes.size(); ++a) {
    std::vector<GridCell> cells;
    std::vector<std::vector<SetOrigin>> cell_origins;
    for (size_t c = 0; c < out.cells.size(); ++c)
      for (size_t v = 0; v < axes[a].values.size(); ++v) {
        GridCell cell = out.cells[c];
        const std::string& value = axes[a].values[v];
        cell.values.push_back(value);
        cell.sets.push_back(axis_sets[a][v].assignment);
        cell.dir += (cell.dir.empty() ? "" : "+") + axes[a].name + "=" + dir_part(value);
        cells.push_back(cell);
        cell_origins.push_back(origins[c]);
        cell_origins.back().push_back(axis_sets[a][v]);
      }
    out.cells = cells;
    origins = cell_origins;
  }
  check_cell_dirs(grid, out.cells);
  return out;
}

}  // namespace hebbsim
