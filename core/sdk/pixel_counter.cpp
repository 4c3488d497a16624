#include <algorithm>
#include <cmath>
#include <hebbsim/pixel_counter.hpp>
#include <stdexcept>

namespace hebbsim {

const char* to_string(Colour colour) {
  switch (colour) {
    case Colour::Red:
      return "red";
    case Colour::Green:
      return "green";
    case Colour::Blue:
      return "blue";
  }
  return "?";
}

RegionGrid default_small_grid() { return {4, 2, 0.25, 0.25, 0.75, 0.75}; }
RegionGrid default_large_grid() { return {5, 2, 0.0, 0.0, 1.0, 1.0}; }

std::vector<Region> grid_regions(const RegionGrid& small, const RegionGrid& large, int width,
                                 int height) {
  std::vector<Region> regions;
  for (const RegionGrid* grid : {&small, &large}) {
    const bool is_small = grid == &small;
    if (grid->cols < 1 || grid->rows < 1)
      throw std::invalid_argument("a region grid needs at least one column and one row");
    if (!(0 <= grid->x0 && grid->x0 < grid->x1 && grid->x1 <= 1 && 0 <= grid->y0 &&
          grid->y0 < grid->y1 && grid->y1 <= 1))
      throw std::invalid_argument("a region grid's area must lie inside [0, 1] x [0, 1]");
    auto edge = [](double from, double to, int i, int n, int pixels) {
      return static_cast<int>(std::lround((from + (to - from) * i / n) * pixels));
    };
    for (int row = 0; row < grid->rows; ++row) {
      for (int col = 0; col < grid->cols; ++col) {
        Region region;
        region.small = is_small;
        region.name =
            std::string(is_small ? "small_" : "large_") + std::to_string(row * grid->cols + col);
        region.x0 = edge(grid->x0, grid->x1, col, grid->cols, width);
        region.x1 = edge(grid->x0, grid->x1, col + 1, grid->cols, width);
        region.y0 = edge(grid->y0, grid->y1, row, grid->rows, height);
        region.y1 = edge(grid->y0, grid->y1, row + 1, grid->rows, height);
        if (region.area() <= 0)
          throw std::invalid_argument("region " + region.name + " has no pixels at " +
                                      std::to_string(width) + "x" + std::to_string(height));
        regions.push_back(region);
      }
    }
  }
  return regions;
}

namespace {

// Branch-free form of PixelCounter::classify over pixels [x0, x1) of a row: a pixel is
// coloured when its largest channel m is at least min_value and beats the middle one; m is
// then the only maximum. Integer arithmetic, so every clone counts the same; the AVX2 clone
// vectorises the interleaved RGB loads (baseline x86-64 cannot).
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
[[gnu::target_clones("avx2", "default")]]
#endif
void count_span(const std::uint8_t* row, int x0, int x1, int min_value, int dominance_64,
                std::array<int, kColours>& counts) {
  int red = 0, green = 0, blue = 0;
  for (int x = x0; x < x1; ++x) {
    const int r = row[3 * x], g = row[3 * x + 1], b = row[3 * x + 2];
    const int m = std::max(r, std::max(g, b));
    const int mid = std::max(std::min(r, g), std::min(std::max(r, g), b));
    const int coloured = (m >= min_value) & (64 * m > dominance_64 * mid);
    red += coloured & (r == m);
    green += coloured & (g == m);
    blue += coloured & (b == m);
  }
  counts[0] += red;
  counts[1] += green;
  counts[2] += blue;
}

}  // namespace

PixelCounter::PixelCounter(std::vector<Region> regions, int width, int height, ColourRule rule)
    : regions_(std::move(regions)), width_(width), height_(height), rule_(rule) {
  if (rule_.min_value < 1 || rule_.min_value > 255)
    throw std::invalid_argument("colour min_value must be in [1, 255]");
  if (!(rule_.dominance >= 1.0)) throw std::invalid_argument("colour dominance must be at least 1");
  if (rule_.dominance > 255) throw std::invalid_argument("colour dominance must be at most 255");

  std::vector<int> xs{0, width_}, ys{0, height_};
  for (const Region& r : regions_) {
    if (r.x0 < 0 || r.y0 < 0 || r.x1 > width_ || r.y1 > height_ || r.area() <= 0)
      throw std::invalid_argument("region " + r.name + " lies outside the " +
                                  std::to_string(width_) + "x" + std::to_string(height_) +
                                  " image");
    xs.insert(xs.end(), {r.x0, r.x1});
    ys.insert(ys.end(), {r.y0, r.y1});
  }
  for (std::vector<int>* edges : {&xs, &ys}) {
    std::sort(edges->begin(), edges->end());
    edges->erase(std::unique(edges->begin(), edges->end()), edges->end());
  }
  auto cells_along = [](const std::vector<int>& edges, int pixels) {
    std::vector<int> cell(pixels);
    for (size_t i = 0; i + 1 < edges.size(); ++i)
      std::fill(cell.begin() + edges[i], cell.begin() + edges[i + 1], static_cast<int>(i));
    return cell;
  };
  cell_of_column_ = cells_along(xs, width_);
  column_edges_ = xs;
  cell_of_row_ = cells_along(ys, height_);
  cell_cols_ = static_cast<int>(xs.size()) - 1;
  const int cell_rows = static_cast<int>(ys.size()) - 1;
  cell_counts_.assign(static_cast<size_t>(cell_cols_) * cell_rows, {0, 0, 0});
  for (const Region& r : regions_) {
    std::vector<int> cells;
    for (int cy = cell_of_row_[r.y0]; cy <= cell_of_row_[r.y1 - 1]; ++cy)
      for (int cx = cell_of_column_[r.x0]; cx <= cell_of_column_[r.x1 - 1]; ++cx)
        cells.push_back(cy * cell_cols_ + cx);
    cells_of_region_.push_back(std::move(cells));
  }
}

std::vector<std::string> PixelCounter::names() const {
  std::vector<std::string> names;
  for (int c = 0; c < kColours; ++c)
    for (const Region& r : regions_)
      names.push_back(std::string(to_string(static_cast<Colour>(c))) + "_" + r.name);
  return names;
}

int PixelCounter::classify(std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
  if (!rule_.coloured(r, g, b)) return -1;
  return r > g && r > b ? 0 : g > b ? 1 : 2;  // the only maximum
}

void PixelCounter::count(const Image& image, std::vector<double>& counts) const {
  if (image.width != width_ || image.height != height_)
    throw std::invalid_argument("pixel counter set up for " + std::to_string(width_) + "x" +
                                std::to_string(height_) + ", image is " +
                                std::to_string(image.width) + "x" + std::to_string(image.height));
  std::fill(cell_counts_.begin(), cell_counts_.end(), std::array<int, kColours>{0, 0, 0});
  const int min_value = rule_.min_value, dominance_64 = rule_.dominance_64();
  // Outside the box no pixel is coloured (Image::coloured_within): count only inside.
  const Image::Box& box = image.coloured_within;
  const int x0 = std::max(box.x0, 0), x1 = std::min(box.x1, width_);
  const int y0 = std::max(box.y0, 0), y1 = std::min(box.y1, height_);
  for (int y = y0; y < y1 && x0 < x1; ++y) {
    const std::uint8_t* row = image.rgb.data() + 3 * static_cast<size_t>(y) * width_;
    std::array<int, kColours>* row_cells = &cell_counts_[cell_of_row_[y] * cell_cols_];
    for (int cell = cell_of_column_[x0]; cell <= cell_of_column_[x1 - 1]; ++cell) {
      count_span(row, std::max(column_edges_[cell], x0), std::min(column_edges_[cell + 1], x1),
                 min_value, dominance_64, row_cells[cell]);
    }
  }
  counts.assign(size(), 0.0);
  for (size_t r = 0; r < regions_.size(); ++r) {
    for (int cell : cells_of_region_[r]) {
      for (int c = 0; c < kColours; ++c)
        counts[index(static_cast<Colour>(c), static_cast<int>(r))] += cell_counts_[cell][c];
    }
  }
}

std::vector<ParamSpec> pixel_counter_parameters() {
  return {
      ParamSpec{"small_grid", ParamType::Doubles, "[4, 2]", "columns and rows of small regions"}.in(
          1, 1000),
      ParamSpec{"small_area", ParamType::Doubles, "[0.25, 0.25, 0.75, 0.75]",
                "part of the image the small grid covers: x0, y0, x1, y1 in fractions of its size"}
          .in(0, 1),
      ParamSpec{"large_grid", ParamType::Doubles, "[5, 2]", "columns and rows of large regions"}.in(
          1, 1000),
      ParamSpec{"large_area", ParamType::Doubles, "[0, 0, 1, 1]",
                "part of the image the large grid covers"}
          .in(0, 1),
      ParamSpec{"min_value", ParamType::Int, "50",
                "a coloured pixel's dominant channel is at least this (0-255)"}
          .in(1, 255),
      ParamSpec{"dominance", ParamType::Double, "2.0",
                "a coloured pixel's dominant channel exceeds each other channel this many times"}
          .in(1, 255),
  };
}

namespace {

RegionGrid grid_param(const Params& params, const std::string& grid_key,
                      const std::string& area_key) {
  const std::vector<double> grid = params.get_doubles(grid_key);
  if (grid.size() != 2 || grid[0] != std::floor(grid[0]) || grid[1] != std::floor(grid[1]))
    params.fail(grid_key, "expected [columns, rows], two positive whole numbers");
  const std::vector<double> area = params.get_doubles(area_key);
  if (area.size() != 4 || !(0 <= area[0] && area[0] < area[2] && area[2] <= 1 && 0 <= area[1] &&
                            area[1] < area[3] && area[3] <= 1))
    params.fail(area_key, "expected [x0, y0, x1, y1] with 0 <= x0 < x1 <= 1 and 0 <= y0 < y1 <= 1");
  return {static_cast<int>(grid[0]), static_cast<int>(grid[1]), area[0], area[1], area[2], area[3]};
}

}  // namespace

PixelCounter make_pixel_counter(const Params& params, int width, int height) {
  const RegionGrid small = grid_param(params, "small_grid", "small_area");
  const RegionGrid large = grid_param(params, "large_grid", "large_area");
  ColourRule rule;
  const long long min_value = params.get_int("min_value");
  rule.min_value = static_cast<int>(min_value);
  rule.dominance = params.get_double("dominance");
  std::vector<Region> regions;
  try {
    regions = grid_regions(small, large, width, height);
  } catch (const std::invalid_argument& e) {
    params.fail("small_grid", e.what());
  }
  return PixelCounter(std::move(regions), width, height, rule);
}

void add_counter_boxes(Overlay& overlay, const std::string& camera, const PixelCounter& counter,
                       const std::vector<double>& counts) {
  if (!counts.empty() && static_cast<int>(counts.size()) != counter.size())
    throw std::invalid_argument("add_counter_boxes: " + std::to_string(counts.size()) +
                                " counts for " + std::to_string(counter.size()) + " counters");
  const Rgba count_colour[kColours] = {{1, 40 / 255.f, 40 / 255.f, 1},
                                       {40 / 255.f, 230 / 255.f, 40 / 255.f, 1},
                                       {70 / 255.f, 110 / 255.f, 1, 1}};
  const auto& regions = counter.regions();
  // Large regions first so that the small ones stay visible on top.
  for (bool small : {false, true}) {
    for (size_t i = 0; i < regions.size(); ++i) {
      const Region& r = regions[i];
      if (r.small != small) continue;
      Overlay::Box box;
      box.camera = camera;
      box.x0 = r.x0, box.y0 = r.y0, box.x1 = r.x1, box.y1 = r.y1;
      box.outline = small ? Rgba{1, 230 / 255.f, 0, 1} : Rgba{1, 1, 1, 1};
      // Small regions are labelled at their top left. Large ones at the corner away from
      // the image centre (top left in the top half, bottom left in the bottom half), which
      // keeps their labels off the small regions in the default layout.
      box.labels_at_top = small || r.y0 + r.y1 < counter.height();
      box.labels.push_back(
          {std::string(small ? "s" : "L") + r.name.substr(r.name.find('_') + 1), box.outline});
      for (int c = 0; c < kColours; ++c) {
        const double n =
            counts.empty() ? 0 : counts[counter.index(static_cast<Colour>(c), static_cast<int>(i))];
        box.labels.push_back({n > 0 ? std::to_string(static_cast<long>(n)) : "", count_colour[c]});
      }
      overlay.boxes.push_back(std::move(box));
    }
  }
}

}  // namespace hebbsim
