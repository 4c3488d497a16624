// What a plugin adds to the pictures of a run (videos, snapshots): boxes with labels on a
// camera's image (e.g. pixel-counter regions) and rows of the HUD (who acts, an error
// gauge). Plugins describe; the host draws (Plugin::draw_overlay, Context::save_image).
#pragma once

#include <hebbsim/world.hpp>
#include <string>
#include <vector>

namespace hebbsim {

struct Overlay {
  struct Line {
    std::string text;  // "" keeps an empty line (labels line up across boxes)
    Rgba colour{1, 1, 1, 1};
  };
  // A rectangle [x0, x1) x [y0, y1) in pixels of `camera`'s image, outlined, with lines of
  // text at its top-left corner (or bottom-left: labels_at_top = false).
  struct Box {
    std::string camera;
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    Rgba outline{1, 1, 1, 1};
    std::vector<Line> labels;
    bool labels_at_top = true;
  };
  // A label box in the HUD (e.g. TEACHER / ROBOT).
  struct Badge {
    std::string text;
    Rgba colour{1, 1, 1, 1};
  };
  // A bar in the HUD: `text` beside a bar filled to `fraction` (0..1; < 0: no bar).
  struct Gauge {
    std::string text;
    double fraction = -1;
    Rgba colour{1, 1, 1, 1};
  };

  std::vector<Box> boxes;  // drawn in this order
  std::vector<Badge> badges;
  std::vector<Gauge> gauges;
};

}  // namespace hebbsim
