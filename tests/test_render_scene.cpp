// The renderer and the pixel counters on the real scene (scenes/icub_table.yaml): the robot,
// the table and the floor are never counted as red, green or blue; a cube in view is; and
// the eye camera follows the gaze; the counters' view keeps every coloured pixel.
#include <gtest/gtest.h>

#include <hebbsim/pixel_counter.hpp>
#include <numeric>
#include <sstream>

#include "csv_table.hpp"
#include "sim_world.hpp"

namespace hebbsim {
namespace {

const std::string kScene = HEBBSIM_SOURCE_DIR "/scenes/icub_table.yaml";

PixelCounter counter_for(const Image& image) {
  return PixelCounter(
      grid_regions(default_small_grid(), default_large_grid(), image.width, image.height),
      image.width, image.height);
}

double total(const std::vector<double>& counts, const PixelCounter& counter, Colour colour) {
  const auto first = counts.begin() + counter.index(colour, 0);
  return std::accumulate(first, first + counter.regions().size(), 0.0);
}

// Centre of the red pixels in the image.
Eigen::Vector2d red_centroid(const Image& image, const PixelCounter& counter) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (counter.classify(p[0], p[1], p[2]) == 0) sum += Eigen::Vector2d(x, y), ++n;
    }
  return n ? Eigen::Vector2d(sum / n) : Eigen::Vector2d(-1, -1);
}

TEST(RenderScene, TheRobotTableAndFloorAreNeverColoured) {
  std::unique_ptr<SimWorld> world = make_world(kScene);
  world->build();
  world->reset();
  for (const char* camera : {"left_eye", "overview"}) {
    SCOPED_TRACE(camera);
    const Image& image = world->render(camera);
    const PixelCounter counter = counter_for(image);
    std::vector<double> counts;
    counter.count(image, counts);
    EXPECT_EQ(std::accumulate(counts.begin(), counts.end(), 0.0), 0.0);
    // The scene is really there: the table's wood and the robot's white differ from the sky.
    int distinct = 0;
    for (size_t i = 3; i < image.rgb.size(); i += 3) distinct += image.rgb[i] != image.rgb[0];
    EXPECT_GT(distinct, image.width * image.height / 4);
  }
}

TEST(RenderScene, ACubeInFrontOfTheHandIsRedInTheEyeAndTheEyeFollowsTheGaze) {
  std::unique_ptr<SimWorld> world = make_world(kScene);
  ObjectSpec cube;
  cube.name = "cube";
  cube.pose.translation() = Eigen::Vector3d(-0.30, -0.10, -0.03);  // on the table
  world->add_object(cube);
  world->build();
  world->reset();
  const Image& eye = world->render("left_eye");
  ASSERT_EQ(eye.width, 320);
  ASSERT_EQ(eye.height, 240);
  const PixelCounter counter = counter_for(eye);
  std::vector<double> counts;
  counter.count(eye, counts);
  EXPECT_GT(total(counts, counter, Colour::Red), 300);  // large regions count it once
  EXPECT_EQ(total(counts, counter, Colour::Green), 0);
  EXPECT_EQ(total(counts, counter, Colour::Blue), 0);
  const Eigen::Vector2d before = red_centroid(eye, counter);

  // Pan the eye for a while: the cube moves in the image.
  const int pan = world->joint_index("eyes_pan");
  world->command_velocity(pan, 0.2);
  for (int i = 0; i < 10; ++i) world->step(0.05);
  world->command_velocity(pan, 0.0);
  const Eigen::Vector2d after = red_centroid(world->render("left_eye"), counter);
  ASSERT_GE(after.x(), 0) << "the cube left the view";
  EXPECT_GT(std::abs(after.x() - before.x()), 10)
      << before.transpose() << " -> " << after.transpose();
}

// The extra object of a render_coloured.csv row, and where it goes once the world is reset.
ObjectSpec extra_object(const testing::CsvRow& row) {
  ObjectSpec spec;
  spec.name = "extra";
  spec.shape = row.str("shape") == "sphere" ? Shape::Sphere : Shape::Box;
  spec.size = Eigen::Vector3d::Constant(row.num("size"));
  std::istringstream colour(row.str("colour"));
  colour >> spec.rgba[0] >> spec.rgba[1] >> spec.rgba[2];
  return spec;
}

Eigen::Vector3d extra_position(const testing::CsvRow& row, const SimWorld& world,
                               const std::string& camera) {
  std::istringstream place(row.str("place"));
  std::string where;
  double a = 0, b = 0;
  place >> where >> a >> b;
  const Eigen::Isometry3d eye = world.camera_pose(camera);
  if (where == "table") {
    const double half = row.str("shape") == "sphere" ? row.num("size") : 0.5 * row.num("size");
    return {a, b, -0.05 + half};
  }
  if (where == "behind_hand")
    return eye.translation() + a * (world.hand_pose().translation() - eye.translation());
  if (where == "before_eye")
    return eye.translation() + a * eye.linear().col(2) + b * eye.linear().col(0);
  throw std::invalid_argument("render_coloured.csv: unknown place " + where);
}

// Pixels that `rule` calls coloured in one image but not the other, or coloured in both
// with other bytes, and pixels outside the view's coloured_within box coloured in the whole
// image (a reader looks only inside it); `coloured` counts the whole image's coloured ones.
int coloured_mismatches(const Image& whole, const Image& view, const ColourRule& rule,
                        int& coloured) {
  EXPECT_EQ(view.rgb.size(), whole.rgb.size());
  const Image::Box& box = view.coloured_within;
  int mismatches = 0;
  coloured = 0;
  for (int y = 0; y < whole.height; ++y)
    for (int x = 0; x < whole.width; ++x) {
      const std::uint8_t *p = whole.pixel(x, y), *q = view.pixel(x, y);
      const bool in_whole = rule.coloured(p[0], p[1], p[2]);
      const bool inside = box.x0 <= x && x < box.x1 && box.y0 <= y && y < box.y1;
      coloured += in_whole;
      mismatches += in_whole != rule.coloured(q[0], q[1], q[2]) ||
                    (in_whole && !std::equal(p, p + 3, q)) || (in_whole && !inside);
    }
  return mismatches;
}

TEST(RenderScene, TheCountersViewKeepsEveryColouredPixel) {
  for (const auto& row : testing::read_table(HEBBSIM_TEST_TABLES "/render_coloured.csv")) {
    SCOPED_TRACE("render_coloured.csv line " + std::to_string(row.line()) + ": " + row.str("why"));
    const std::string camera = row.str("camera");
    const bool extra = row.str("place") != "none";
    std::unique_ptr<SimWorld> world = make_world(kScene);
    ObjectSpec cube;
    cube.name = "cube";
    cube.pose.translation() = Eigen::Vector3d(-0.30, -0.10, -0.03);
    world->add_object(cube);
    if (extra) world->add_object(extra_object(row));
    world->build();
    world->reset();
    if (extra) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() = extra_position(row, *world, camera);
      world->set_object_pose(1, pose);
    }
    ColourRule rule;
    rule.min_value = row.integer("min_value");
    rule.dominance = row.num("dominance");
    const Image whole = world->render(camera);
    const Image& coloured = world->render_coloured(camera, rule);
    int coloured_pixels = 0, left_out = 0;
    EXPECT_EQ(coloured_mismatches(whole, coloured, rule, coloured_pixels), 0)
        << "of " << coloured_pixels << " coloured pixels";
    for (size_t i = 0; i < whole.rgb.size(); i += 3)
      left_out += !std::equal(&whole.rgb[i], &whole.rgb[i] + 3, &coloured.rgb[i]);
    if (row.str("focuses") == "yes") {
      EXPECT_GT(left_out, 0);
    } else if (row.str("focuses") == "no") {
      EXPECT_EQ(left_out, 0);
    }
  }
}

// The counters' view is read back only where something was drawn, now or in an earlier
// frame: a view after another, with the object moved across the image or out of it, must
// still be the whole image's coloured pixels and counts.
TEST(RenderScene, EachCountersViewForgetsThePreviousOne) {
  const std::vector<Eigen::Vector2d> cube_at = {{-0.30, -0.10}, {-0.24, 0.06},  {-0.30, -0.33},
                                                {0.40, 0.0},    {-0.30, -0.10}, {-0.22, -0.17}};
  auto make = [&] {
    std::unique_ptr<SimWorld> world = make_world(kScene);
    ObjectSpec cube;
    cube.name = "cube";
    world->add_object(cube);
    world->build();
    world->reset();
    return world;
  };
  // `seen` renders only counters' views, except once in the middle; `truth` whole images.
  std::unique_ptr<SimWorld> seen = make(), truth = make();
  const ColourRule rule;
  for (size_t k = 0; k < 2 * cube_at.size(); ++k) {
    const Eigen::Vector2d& xy = cube_at[k % cube_at.size()];
    SCOPED_TRACE("view " + std::to_string(k) + ", cube at " + std::to_string(xy.x()) + " " +
                 std::to_string(xy.y()));
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(xy.x(), xy.y(), -0.03);
    for (SimWorld* w : {seen.get(), truth.get()}) w->set_object_pose(0, pose);
    if (k == cube_at.size()) seen->render("left_eye");  // a whole image in between
    const Image& coloured = seen->render_coloured("left_eye", rule);
    const Image& whole = truth->render("left_eye");
    int coloured_pixels = 0;
    EXPECT_EQ(coloured_mismatches(whole, coloured, rule, coloured_pixels), 0)
        << "of " << coloured_pixels << " coloured pixels";
    const PixelCounter counter = counter_for(whole);
    std::vector<double> from_view, from_whole;
    counter.count(coloured, from_view);
    counter.count(whole, from_whole);
    EXPECT_EQ(from_view, from_whole);
    EXPECT_EQ(coloured_pixels > 0, xy.x() < 0) << "the cube is in view unless behind the robot";
  }
}

}  // namespace
}  // namespace hebbsim
