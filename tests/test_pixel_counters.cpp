// Pixel counters: the colour rule, which regions an object lights, counts that never fall
// as an object approaches, and the pixel_counters plugin on the bus (driven by a RenderedWorld).
#include <gtest/gtest.h>

#include <algorithm>
#include <hebbsim/config.hpp>
#include <hebbsim/pixel_counter.hpp>
#include <hebbsim/testing.hpp>
#include <numeric>
#include <random>
#include <set>

#include "csv_table.hpp"
#include "kit.hpp"
#include "render/video.hpp"
#include "rendered_world.hpp"

namespace hebbsim {
namespace {

using testing::box_at;
using testing::CsvRow;
using testing::read_table;
using testing::RenderedWorld;
using testing::sphere_at;

Rgba rgba_of(const std::string& colour) {
  if (colour == "red") return {1, 0, 0, 1};
  if (colour == "green") return {0, 1, 0, 1};
  if (colour == "blue") return {0, 0, 1, 1};
  throw std::invalid_argument("colour " + colour);
}

int colour_index(const std::string& colour) {
  return colour == "red" ? 0 : colour == "green" ? 1 : colour == "blue" ? 2 : -1;
}

PixelCounter default_counter() {
  return PixelCounter(grid_regions(default_small_grid(), default_large_grid(), 320, 240), 320, 240);
}

// The robot's and the table's colours, behind where the tests put objects (z > 2 m).
std::vector<Visual> distractors() {
  std::vector<Visual> scene;
  scene.push_back(box_at({0, 1.0, 3.0}, {5.0, 0.1, 2.0}, {0.55f, 0.4f, 0.25f, 1}));  // table
  scene.push_back(box_at({-0.6, -0.3, 2.4}, {0.3, 0.5, 0.2}, {0.92f, 0.92f, 0.92f, 1}));
  scene.push_back(box_at({0.6, -0.3, 2.6}, {0.25, 0.25, 0.25}, {0.96f, 0.76f, 0.63f, 1}));
  Visual arm;
  arm.shape = Shape::Capsule;
  arm.size = {0.08, 0, 0.8};
  arm.rgba = {0.3f, 0.3f, 0.3f, 1};
  arm.pose.linear() = Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  arm.pose.translation() = Eigen::Vector3d(0, 0.35, 2.5);
  scene.push_back(arm);
  Visual hand = arm;
  hand.shape = Shape::Cylinder;
  hand.size = {0.1, 0, 0.2};
  hand.rgba = {0.08f, 0.08f, 0.08f, 1};
  hand.pose.translation() = Eigen::Vector3d(-0.25, 0.1, 2.3);
  scene.push_back(hand);
  return scene;
}

// The object of a table row, its image centred at pixel (u, v) with its centre at depth z.
Visual object_of(const CsvRow& row, double u, double v, double z) {
  const CameraSpec eye = testing::left_eye_spec();
  const Eigen::Vector3d centre((u - eye.cx) * z / eye.fx, (v - eye.cy) * z / eye.fy, z);
  const double size = row.num("size");
  const Rgba rgba = rgba_of(row.str("colour"));
  return row.str("shape") == "cube" ? box_at(centre, {size, size, size}, rgba)
                                    : sphere_at(centre, size, rgba);
}

TEST(PixelCounters, ColourRuleClassifiesTheTable) {
  const PixelCounter counter = default_counter();
  for (const auto& row : read_table(HEBBSIM_TEST_TABLES "/colour_classes.csv")) {
    SCOPED_TRACE("colour_classes.csv line " + std::to_string(row.line()) + ": " + row.str("what"));
    EXPECT_EQ(counter.classify(row.integer("r"), row.integer("g"), row.integer("b")),
              colour_index(row.str("class")));
  }
}

TEST(PixelCounters, CountingAgreesWithClassifyingEachPixel) {
  // Random pixels near the colour rule's edges, and regions that overlap and do not tile.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> channel(0, 255);
  Image image;
  image.width = 97, image.height = 61;
  for (int i = 0; i < image.width * image.height; ++i) {
    const int dominant = channel(rng);
    std::uint8_t p[3] = {static_cast<std::uint8_t>(channel(rng) / 3),
                         static_cast<std::uint8_t>(channel(rng) / 3),
                         static_cast<std::uint8_t>(channel(rng) / 3)};
    p[i % 3] = static_cast<std::uint8_t>(dominant);
    if (i % 7 == 0) p[(i + 1) % 3] = p[i % 3];  // ties
    image.rgb.insert(image.rgb.end(), p, p + 3);
  }
  const std::vector<Region> regions = {{"small_0", true, 0, 0, 97, 61},
                                       {"small_1", true, 10, 5, 40, 33},
                                       {"large_0", false, 30, 20, 90, 60},
                                       {"large_1", false, 96, 60, 97, 61}};
  for (ColourRule rule : {ColourRule{}, ColourRule{30, 1.0}, ColourRule{120, 1.3}}) {
    const PixelCounter counter(regions, image.width, image.height, rule);
    std::vector<double> counts;
    counter.count(image, counts);
    std::vector<double> expected(counter.size(), 0.0);
    for (size_t r = 0; r < regions.size(); ++r)
      for (int y = regions[r].y0; y < regions[r].y1; ++y)
        for (int x = regions[r].x0; x < regions[r].x1; ++x) {
          const std::uint8_t* p = image.pixel(x, y);
          const int c = counter.classify(p[0], p[1], p[2]);
          if (c >= 0) ++expected[counter.index(static_cast<Colour>(c), static_cast<int>(r))];
        }
    EXPECT_EQ(counts, expected);
    EXPECT_GT(expected[counter.index(Colour::Green, 0)], 100);
  }
}

TEST(PixelCounters, DefaultLayoutHas8SmallAnd10LargeRegionsPerColour) {
  const PixelCounter counter = default_counter();
  ASSERT_EQ(counter.size(), 54);
  const auto& regions = counter.regions();
  EXPECT_EQ(std::count_if(regions.begin(), regions.end(), [](const Region& r) { return r.small; }),
            8);
  // Small: 40 x 60 px cells over x 80-240, y 60-180; large: 64 x 120 px over the image.
  EXPECT_EQ(regions[0].x0, 80);
  EXPECT_EQ(regions[0].y0, 60);
  EXPECT_EQ(regions[7].x1, 240);
  EXPECT_EQ(regions[7].y1, 180);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(regions[i].area(), 40 * 60);
  for (int i = 8; i < 18; ++i) EXPECT_EQ(regions[i].area(), 64 * 120);
  const std::vector<std::string> names = counter.names();
  EXPECT_EQ(names[0], "red_small_0");
  EXPECT_EQ(names[8], "red_large_0");
  EXPECT_EQ(names[18], "green_small_0");
  EXPECT_EQ(names[53], "blue_large_9");
}

TEST(PixelCounters, ObjectsLightTheirColourInTheExpectedRegionsOnly) {
  RenderedWorld world;
  const PixelCounter counter = default_counter();
  for (const auto& row : read_table(HEBBSIM_TEST_TABLES "/pixel_regions.csv")) {
    SCOPED_TRACE("pixel_regions.csv line " + std::to_string(row.line()));
    world.scene = distractors();
    world.scene.push_back(object_of(row, row.num("u"), row.num("v"), row.num("Z")));
    std::vector<double> counts;
    counter.count(world.render("left_eye"), counts);

    const int colour = colour_index(row.str("colour"));
    std::set<int> lit;
    for (int r : row.ints("small")) lit.insert(counter.index(static_cast<Colour>(colour), r));
    for (int r : row.ints("large")) lit.insert(counter.index(static_cast<Colour>(colour), 8 + r));
    const std::vector<std::string> names = counter.names();
    for (int i = 0; i < counter.size(); ++i) {
      if (lit.count(i))
        EXPECT_GT(counts[i], 30) << names[i];  // a quarter of the object at least
      else
        EXPECT_EQ(counts[i], 0) << names[i];
    }
    // Every pixel of the object lies in exactly one large region: their sum is its area.
    const auto first_large = counts.begin() + counter.index(static_cast<Colour>(colour), 8);
    const double large_total = std::accumulate(first_large, first_large + 10, 0.0);
    if (row.ints("small").size() == 1) {
      EXPECT_EQ(counts[*lit.begin()], large_total);
    }
  }
}

TEST(PixelCounters, CountsGrowAsAnObjectComesCloser) {
  RenderedWorld world;
  const PixelCounter counter = default_counter();
  for (const auto& row : read_table(HEBBSIM_TEST_TABLES "/pixel_approach.csv")) {
    SCOPED_TRACE("pixel_approach.csv line " + std::to_string(row.line()));
    const int steps = row.integer("steps");
    std::vector<double> previous(counter.size(), 0.0);
    double first_total = 0, total = 0;
    for (int s = 0; s <= steps; ++s) {
      const double z = row.num("z_far") + (row.num("z_near") - row.num("z_far")) * s / steps;
      world.scene = distractors();
      world.scene.push_back(object_of(row, row.num("u"), row.num("v"), z));
      std::vector<double> counts;
      counter.count(world.render("left_eye"), counts);
      for (int i = 0; i < counter.size(); ++i)
        EXPECT_GE(counts[i], previous[i]) << counter.names()[i] << " at z " << z;
      previous = counts;
      total = std::accumulate(counts.begin(), counts.end(), 0.0);
      if (s == 0) first_total = total;
    }
    // The image area grows with 1 / z^2: at least 10 times over these approaches.
    EXPECT_GT(first_total, 0);
    EXPECT_GT(total, 10 * first_total);
  }
}

TEST(PixelCounters, RegionsCanBeChosenByParameters) {
  const Node given = parse_yaml_string(
      "small_grid: [2, 2]\nsmall_area: [0.4, 0.4, 0.6, 0.6]\nlarge_grid: [3, 1]\n"
      "min_value: 80\ndominance: 3\n",
      "test");
  const PixelCounter counter =
      make_pixel_counter(Params(pixel_counter_parameters(), given, "pixel_counters"), 320, 240);
  ASSERT_EQ(counter.size(), 3 * 7);
  EXPECT_EQ(counter.regions()[0].x0, 128);
  EXPECT_EQ(counter.regions()[3].y1, 144);
  EXPECT_EQ(counter.regions()[6].x1, 320);
  EXPECT_EQ(counter.classify(70, 0, 0), -1);    // below min_value 80
  EXPECT_EQ(counter.classify(200, 80, 0), -1);  // 200 < 3 x 80
  EXPECT_EQ(counter.classify(200, 60, 0), 0);

  for (const char* bad : {"small_grid: [4]", "small_area: [0.5, 0.2, 0.4, 0.8]", "min_value: 0",
                          "dominance: 0.5", "large_grid: [2.5, 1]"}) {
    SCOPED_TRACE(bad);
    // Ranges are checked with the parameters, the rest by make_pixel_counter.
    EXPECT_THROW(make_pixel_counter(Params(pixel_counter_parameters(),
                                           parse_yaml_string(bad, "test"), "pixel_counters"),
                                    320, 240),
                 ConfigError);
  }
}

// ---- The plugin ----

// The plugin as a run has it: 20 Hz ticks on the rendered world.
class PixelCountersPlugin : public ::testing::Test {
 protected:
  void configured(const std::string& yaml) {
    testing::add_plugin(run_, "pixel_counters", "pixels", yaml);
    run_.start();
  }

  RenderedWorld world_;
  testing::TestRun run_{&world_, {1, 20, 20}};
};

TEST_F(PixelCountersPlugin, PublishesTheCountsWithTableIMetadata) {
  world_.scene = distractors();
  world_.scene.push_back(box_at({0, 0, 0.5}, {0.04, 0.04, 0.04}, {1, 0, 0, 1}));
  configured("snapshot_attempts: []");
  const Signal& pixels = run_.bus().get("pixels");
  ASSERT_EQ(pixels.channels.size(), 54u);
  for (const Channel& c : pixels.channels) {
    const bool small = c.name.find("_small_") != std::string::npos;
    EXPECT_EQ(c.min, small ? 120 : 400) << c.name;
    EXPECT_EQ(c.max, small ? 1600 : 3200) << c.name;
    EXPECT_EQ(c.neurons, 20) << c.name;
    EXPECT_EQ(c.unit, "px");
  }
  std::vector<double> expected;
  default_counter().count(world_.render("left_eye"), expected);
  EXPECT_EQ(pixels.values, expected);
  EXPECT_GT(pixels.values[default_counter().index(Colour::Red, 1)], 0);

  // step() follows the world: move the cube to the far right.
  run_.begin();
  world_.scene.back().pose.translation() = Eigen::Vector3d(0.25, 0.1, 0.5);
  run_.tick();
  default_counter().count(world_.render("left_eye"), expected);
  EXPECT_EQ(run_.bus().get("pixels").values, expected);
  EXPECT_EQ(run_.bus().get("pixels").values[default_counter().index(Colour::Red, 1)], 0);
  EXPECT_GT(run_.bus().get("pixels").values[default_counter().index(Colour::Red, 8 + 9)], 0);
}

// A sensor first steps one tick into the attempt: the view "at 0 s" is the one at 0.05 s.
TEST_F(PixelCountersPlugin, WritesCounterViewsAtTheChosenAttemptsAndTimes) {
  world_.scene.push_back(sphere_at({0, 0, 0.5}, 0.03, {0, 1, 0, 1}));
  configured("snapshot_attempts: [1]\nsnapshot_times: [0, 2]\nsnapshot_scale: 2");
  for (int attempt = 0; attempt < 2; ++attempt) {
    run_.begin();
    run_.tick(60);  // 3 s at 20 Hz
    run_.end();
  }
  const auto& saved = run_.saved_images();
  ASSERT_EQ(saved.size(), 2u);
  EXPECT_EQ(saved[0].file, "pixels_attempt001_t00.05s.png");
  EXPECT_EQ(saved[1].file, "pixels_attempt001_t02.00s.png");
  EXPECT_EQ(saved[0].overlay.boxes.size(), 18u) << "every region";
  // What the host writes: the eye enlarged twice, the regions drawn on it.
  const Image view = draw_overlay_boxes(saved[0].image, saved[0].overlay, "", saved[0].scale);
  EXPECT_EQ(view.width, 640);
  EXPECT_EQ(view.height, 480);
  const std::uint8_t* centre =
      view.pixel(335, 228);  // inside the sphere, off the outlines and labels
  EXPECT_GT(centre[1], 2 * centre[0]);
  const std::uint8_t* edge = view.pixel(0, 0);  // the outline of the first large region
  EXPECT_EQ(edge[0], 255);
  EXPECT_EQ(edge[1], 255);
  EXPECT_EQ(edge[2], 255);
}

TEST_F(PixelCountersPlugin, RejectsAnUnknownCamera) {
  EXPECT_THROW(configured("camera: right_eye"), ConfigError);
}

}  // namespace
}  // namespace hebbsim
