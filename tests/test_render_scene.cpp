// The renderer and the pixel counters on the real scene (scenes/icub_table.yaml): the robot,
// the table and the floor are never counted as red, green or blue; a cube in view is; and
// the eye camera follows the gaze.
#include <gtest/gtest.h>

#include <hebbsim/pixel_counter.hpp>
#include <numeric>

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

}  // namespace
}  // namespace hebbsim
