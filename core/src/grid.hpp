// A sweep's grid (grid.cpp): the axes of a sweep file's `grid:` crossed into cells.
#pragma once

#include <cstdint>
#include <hebbsim/config.hpp>
#include <string>
#include <vector>

namespace hebbsim {

// The most cells a grid may have: checked before it is expanded.
inline constexpr std::uint64_t kMaxGridCells = 1000;

// One axis of a parameter grid: a --set path and the values it takes.
struct GridAxis {
  std::string path;                 // e.g. "plugins.net.params.eta"
  std::string name;                 // short: the path's last part, unless two axes share it
  std::vector<std::string> values;  // YAML, flow style: what --set gets
};

// One point of the grid: a value of every axis.
struct GridCell {
  std::vector<std::string> values;  // one per axis
  std::vector<std::string> sets;    // path=value, one per axis
  std::string dir;                  // "eta=0.01+delays_s=..."; "" without a grid
};

// A --set and where the sweep file wrote it: its errors are reported there.
struct SetOrigin {
  std::string assignment;
  Location where;
};

struct Grid {
  std::vector<GridAxis> axes;
  std::vector<GridCell> cells;
  std::vector<std::vector<SetOrigin>> origins;  // per cell: where each of its sets is written
};

// Throws ConfigError at the key or value: not a map of paths to non-empty lists, more than
// kMaxGridCells cells, a path that is not one (or `seed`, which every run sets itself), two
// paths where one holds the other, values that are not one line, two cells of one name.
Grid expand_grid(const Node& grid);

}  // namespace hebbsim
