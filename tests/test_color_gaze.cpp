// The colour-tracking gaze (plugins/actuators/color_gaze): bad colour ranges and other bad
// parameters are refused at the key (color_gaze_bad_params.csv); the segmentation finds the
// largest blob of the colour, hue wrap-around included, and the head turns towards it
// (color_gaze_blobs.csv); on the Simbody world it keeps a red cup moved across the table
// near the image centre (color_gaze_tracking.csv).
#include <gtest/gtest.h>

#include <cmath>
#include <hebbsim/testing.hpp>
#include <map>
#include <memory>
#include <sstream>

#include "csv_table.hpp"
#include "kit.hpp"
#include "world/icub_world.hpp"

namespace hebbsim::testing {
namespace {

constexpr double kDeg = M_PI / 180.0;

// FakeWorld's camera sits at the origin looking along +z (x right, y down); its head joints
// turn about the camera's x (pitch, tilt) and y (yaw, pan) axes.
class HeadWorld : public FakeWorld {
 public:
  std::pair<Eigen::Vector3d, Eigen::Vector3d> joint_axis(int joint) const override {
    const std::string& name = joint_names().at(joint);
    const bool pitch = name == "neck_pitch" || name == "eyes_tilt";
    return {Eigen::Vector3d::Zero(), pitch ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()};
  }
};

// The gaze as a run has it (20 Hz), an attempt begun.
struct GazeUnderTest {
  HeadWorld world;
  TestRun run{&world, {1, 20, 20}};

  explicit GazeUnderTest(const std::string& yaml) {
    add_plugin(run, "color_gaze", "gaze", yaml);
    run.start();
    run.begin();
  }
  const Signal& blob() { return run.bus().get("gaze.blob"); }
};

TEST(ColorGaze, RefusesBadParametersAtTheKey) {
  for (const CsvRow& row : read_table(HEBBSIM_TEST_TABLES "/color_gaze_bad_params.csv")) {
    SCOPED_TRACE(row.str("name"));
    try {
      GazeUnderTest g(row.text("params"));
      ADD_FAILURE() << "line " << row.line() << ": no error";
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("gaze.yaml:" + row.str("where") + ": error: "), std::string::npos)
          << what;
      EXPECT_NE(what.find(row.text("message")), std::string::npos) << what;
    }
  }
}

TEST(ColorGaze, AcceptsAHueRangeThatWrapsAndOneThatDoesNot) {
  for (const char* yaml : {"{hue_min: 175, hue_max: 5}", "{hue_min: 5, hue_max: 175}",
                           "{hue_min: 90, hue_max: 90}", "{sat_min: 0, sat_max: 0}"})
    EXPECT_NO_THROW(GazeUnderTest g(yaml)) << yaml;
}

// A black 320 x 240 image with the rectangles of a table cell.
Image image_of(const std::string& rects) {
  Image image;
  image.width = 320;
  image.height = 240;
  image.rgb.assign(3 * 320 * 240, 0);
  std::istringstream cells(rects);
  for (std::string rect; std::getline(cells, rect, '|');) {
    std::istringstream in(rect);
    int x0, y0, x1, y1, r, g, b;
    in >> x0 >> y0 >> x1 >> y1 >> r >> g >> b;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        std::uint8_t* p = &image.rgb[3 * (y * 320 + x)];
        p[0] = static_cast<std::uint8_t>(r), p[1] = static_cast<std::uint8_t>(g),
        p[2] = static_cast<std::uint8_t>(b);
      }
  }
  return image;
}

void expect_turn(const std::string& expected, double rate, const char* joint) {
  if (expected == ".") return;
  if (expected == "0")
    EXPECT_EQ(rate, 0.0) << joint;
  else
    EXPECT_GT(expected == "+" ? rate : -rate, 1e-6) << joint << " turns the wrong way: " << rate;
}

TEST(ColorGaze, FindsTheLargestBlobOfTheColourAndTurnsTowardsIt) {
  for (const CsvRow& row : read_table(HEBBSIM_TEST_TABLES "/color_gaze_blobs.csv")) {
    SCOPED_TRACE(row.str("name"));
    GazeUnderTest g(row.text("params"));
    g.world.set_image("left_eye", image_of(row.str("rects")));
    g.run.tick();
    const std::vector<double>& blob = g.blob().values;
    EXPECT_EQ(blob[3], row.num("seen"));
    EXPECT_DOUBLE_EQ(blob[0], row.num("x"));
    EXPECT_DOUBLE_EQ(blob[1], row.num("y"));
    EXPECT_EQ(blob[2], row.num("area"));
    const World& w = g.world;
    expect_turn(row.str("yaw"), g.world.commanded_velocity(w.joint_index("neck_yaw")), "neck_yaw");
    expect_turn(row.str("yaw"), g.world.commanded_velocity(w.joint_index("eyes_pan")), "eyes_pan");
    expect_turn(row.str("pitch"), g.world.commanded_velocity(w.joint_index("neck_pitch")),
                "neck_pitch");
    expect_turn(row.str("pitch"), g.world.commanded_velocity(w.joint_index("eyes_tilt")),
                "eyes_tilt");
  }
}

TEST(ColorGaze, HoldsStillWhenTheBlobIsLost) {
  GazeUnderTest g("{}");
  g.world.set_image("left_eye", image_of("250 100 270 140 220 20 20"));
  g.run.tick();
  EXPECT_NE(g.world.commanded_velocity(g.world.joint_index("neck_yaw")), 0.0);
  g.world.set_image("left_eye", image_of(""));
  g.run.tick();
  EXPECT_EQ(g.blob().values[3], 0.0);
  for (const char* joint : {"neck_pitch", "neck_yaw", "eyes_tilt", "eyes_pan"})
    EXPECT_EQ(g.world.commanded_velocity(g.world.joint_index(joint)), 0.0) << joint;
}

// ---- On the Simbody world: a cup moved along a path while the gaze tracks it ----

// "x y | x y | ...": the path's corners on the table (m).
std::vector<Eigen::Vector2d> path_of(const std::string& text) {
  std::vector<Eigen::Vector2d> path;
  std::istringstream cells(text);
  for (std::string cell; std::getline(cells, cell, '|');) {
    std::istringstream in(cell);
    double x, y;
    in >> x >> y;
    path.emplace_back(x, y);
  }
  return path;
}

// Where along the path the cup is after `s` metres (it stops at the end).
Eigen::Vector2d along(const std::vector<Eigen::Vector2d>& path, double s) {
  for (size_t i = 1; i < path.size(); ++i) {
    const double length = (path[i] - path[i - 1]).norm();
    if (s <= length) return path[i - 1] + (path[i] - path[i - 1]) * (s / length);
    s -= length;
  }
  return path.back();
}

TEST(ColorGaze, KeepsACupMovedAcrossTheTableNearTheImageCentre) {
  for (const CsvRow& row : read_table(HEBBSIM_TEST_TABLES "/color_gaze_tracking.csv")) {
    SCOPED_TRACE(row.str("name"));
    std::unique_ptr<SimWorld> world = make_world(HEBBSIM_SOURCE_DIR "/scenes/icub_table.yaml");
    TestRun run(world.get(), {1, 20, 20});
    const double top = -0.05, height = 0.08;
    const std::vector<Eigen::Vector2d> path = path_of(row.str("path"));
    ObjectSpec cup;  // cup_moving's cup
    cup.name = "cup";
    cup.shape = Shape::Cylinder;
    cup.size = {0.0375, 0.0375, height};
    cup.rgba = {0.85f, 0.05f, 0.05f, 1};
    cup.mass = 0.15;
    cup.pose.translation() = Eigen::Vector3d(path[0].x(), path[0].y(), top + height / 2);
    const int id = world->add_object(cup);
    add_plugin(run, "color_gaze", "gaze");
    run.start();
    run.begin();

    const CameraSpec& eye = world->cameras().at(0);
    const double speed = row.num("speed"), settle_s = row.num("settle_s"), dt = 0.05;
    double length = 0;
    for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
    double worst = 0, worst_centre = 0;
    int seen = 0, ticks = 0;
    // 1 s at rest, along the path at `speed`, 1 s at rest at its end.
    for (int tick = 0; tick * dt < length / speed + 2; ++tick) {
      const double t = tick * dt;
      const Eigen::Vector2d xy = along(path, std::max(0.0, t - 1) * speed);
      world->set_object_pose(
          id, Eigen::Isometry3d(Eigen::Translation3d(xy.x(), xy.y(), top + height / 2)));
      run.tick();  // the gaze looks and turns, then the physics steps dt
      run.scheduler().sync_world();
      for (int j = 0; j < 12; ++j) {
        const auto [lower, upper] = world->joint_limits(j);
        ASSERT_GE(world->joint_angle(j), lower - 1e-9);
        ASSERT_LE(world->joint_angle(j), upper + 1e-9);
      }
      if (t < settle_s) continue;
      const std::vector<double>& blob = run.bus().get("gaze.blob").values;
      ++ticks;
      seen += blob[3] > 0.5;
      worst = std::max(worst, std::hypot(blob[0] - eye.cx, blob[1] - eye.cy));
      // The cup's centre, projected: what the blob is, not something else red.
      const Eigen::Vector3d c =
          world->camera_pose(eye.name).inverse() * world->object_pose(id).translation();
      worst_centre =
          std::max(worst_centre, std::hypot(eye.fx * c.x() / c.z(), eye.fy * c.y() / c.z()));
    }
    EXPECT_EQ(seen, ticks) << "the cup was lost";
    EXPECT_LT(worst, row.num("bound_px")) << "blob centroid off the image centre";
    EXPECT_LT(worst_centre, row.num("bound_px") + 10) << "cup centre off the image centre";
  }
}

}  // namespace
}  // namespace hebbsim::testing
