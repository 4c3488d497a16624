// Coloured-pixel counting over rectangular image regions: the vision input of the paper
// (Table I: per colour 8 small and 10 large counters). Layout, classification and channel
// order are documented in docs/vision.md.
#pragma once

#include <array>
#include <cstdint>
#include <hebbsim/export.hpp>
#include <hebbsim/overlay.hpp>
#include <hebbsim/params.hpp>
#include <hebbsim/world.hpp>
#include <string>
#include <vector>

namespace hebbsim {

enum class Colour { Red = 0, Green = 1, Blue = 2 };
inline constexpr int kColours = 3;
HEBBSIM_API const char* to_string(Colour colour);  // "red", "green", "blue"

// A rectangle of pixels [x0, x1) x [y0, y1).
struct Region {
  std::string name;  // "small_3", "large_0"
  bool small = true;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int area() const { return (x1 - x0) * (y1 - y0); }
};

// cols x rows equal cells over the part [x0, x1] x [y0, y1] of the image, in fractions of
// its width and height; cells numbered row by row from the top left.
struct RegionGrid {
  int cols = 1, rows = 1;
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
};

// The default layout: small regions a 4 x 2 grid over the central half of the image (where
// the gaze keeps the hand and the objects it pushes), large regions a 5 x 2 grid over the
// whole image (the periphery, and the top/bottom split the random-sphere distractor tests).
HEBBSIM_API RegionGrid default_small_grid();
HEBBSIM_API RegionGrid default_large_grid();

// The small grid's regions, then the large grid's, in pixels of a width x height image.
HEBBSIM_API std::vector<Region> grid_regions(const RegionGrid& small, const RegionGrid& large,
                                             int width, int height);

class HEBBSIM_API PixelCounter {
 public:
  PixelCounter(std::vector<Region> regions, int width, int height, ColourRule rule = {});

  const ColourRule& rule() const { return rule_; }

  const std::vector<Region>& regions() const { return regions_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Number of counters: kColours x regions, colour-major (all red regions first).
  int size() const { return kColours * static_cast<int>(regions_.size()); }
  int index(Colour colour, int region) const {
    return static_cast<int>(colour) * static_cast<int>(regions_.size()) + region;
  }
  // "red_small_3" and so on, in counter order.
  std::vector<std::string> names() const;

  // -1 for no colour, else the Colour's value.
  int classify(std::uint8_t r, std::uint8_t g, std::uint8_t b) const;

  // Counts per counter (size() values). The image must be width() x height(); only its
  // coloured_within box is looked at.
  void count(const Image& image, std::vector<double>& counts) const;

 private:
  std::vector<Region> regions_;
  int width_, height_;
  ColourRule rule_;
  // The image is cut along every region edge into cells; a pixel adds to its cell, and a
  // region sums the cells it covers (so overlapping regions cost one pass).
  std::vector<int> cell_of_column_, cell_of_row_, column_edges_;
  int cell_cols_ = 0;
  std::vector<std::vector<int>> cells_of_region_;
  mutable std::vector<std::array<int, kColours>> cell_counts_;
};

// The parameters that choose the layout and the colour rule (small_grid, small_area,
// large_grid, large_area, min_value, dominance), with the defaults above; the
// pixel_counters plugin declares them; a vision plugin of one's own may too.
HEBBSIM_API std::vector<ParamSpec> pixel_counter_parameters();
// Throws a located ConfigError (Params::fail) for a grid or rule that makes no sense.
HEBBSIM_API PixelCounter make_pixel_counter(const Params& params, int width, int height);

// The regions as boxes on `camera`'s image (Fig. 16): small ones outlined in yellow on top
// of the large ones in white, each labelled (s3, L0) with its non-zero counts in their
// colour; `counts` empty: outlines and labels only.
HEBBSIM_API void add_counter_boxes(Overlay& overlay, const std::string& camera,
                                   const PixelCounter& counter, const std::vector<double>& counts);

}  // namespace hebbsim
