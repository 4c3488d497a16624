// The OSMesa renderer: pinhole projection exactly as the intrinsics say, primitive sizes as
// world.hpp defines them, determinism, images per camera.
#include <gtest/gtest.h>

#include <cmath>

#include "csv_table.hpp"
#include "render/renderer.hpp"
#include "rendered_world.hpp"

namespace hebbsim {
namespace {

using testing::box_at;
using testing::read_table;
using testing::sphere_at;

constexpr double kPi = 3.14159265358979323846;
const Rgba kRed{1, 0, 0, 1};

bool is_object(const Image& image, int x, int y) {  // red against the grey background
  const std::uint8_t* p = image.pixel(x, y);
  return p[0] > p[1] + 40 && p[0] > p[2] + 40;
}

struct Extent {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1, pixels = 0;
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

Extent object_extent(const Image& image) {
  Extent e;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (is_object(image, x, y)) {
        e.x0 = std::min(e.x0, x), e.x1 = std::max(e.x1, x);
        e.y0 = std::min(e.y0, y), e.y1 = std::max(e.y1, y);
        ++e.pixels;
      }
  return e;
}

TEST(Render, ProjectionMatchesThePinholeIntrinsics) {
  Renderer renderer;
  for (const auto& row : read_table(HEBBSIM_TEST_TABLES "/render_projection.csv")) {
    SCOPED_TRACE("render_projection.csv line " + std::to_string(row.line()));
    CameraSpec camera;
    camera.name = "camera";
    camera.width = row.integer("width");
    camera.height = row.integer("height");
    camera.fx = row.num("fx"), camera.fy = row.num("fy");
    camera.cx = row.num("cx"), camera.cy = row.num("cy");
    Eigen::Isometry3d camera_pose = Eigen::Isometry3d::Identity();
    camera_pose.translation() = Eigen::Vector3d(row.num("tx"), row.num("ty"), row.num("tz"));
    camera_pose.linear() =
        Eigen::AngleAxisd(row.num("angle_deg") * kPi / 180,
                          Eigen::Vector3d(row.num("ax"), row.num("ay"), row.num("az")).normalized())
            .toRotationMatrix();

    const double X = row.num("X"), Y = row.num("Y"), Z = row.num("Z");
    const double hw = row.num("hw"), hh = row.num("hh"), thickness = 1e-5;
    Visual square = box_at({X, Y, Z}, {2 * hw, 2 * hh, thickness}, kRed);
    square.pose = camera_pose * square.pose;  // square parallel to the image plane
    const Image& image = renderer.render({square}, camera, camera_pose);
    ASSERT_EQ(image.width, camera.width);
    ASSERT_EQ(image.height, camera.height);
    ASSERT_EQ(image.rgb.size(), 3u * camera.width * camera.height);

    const double front = Z - thickness / 2;
    const double u0 = camera.fx * (X - hw) / front + camera.cx;
    const double u1 = camera.fx * (X + hw) / front + camera.cx;
    const double v0 = camera.fy * (Y - hh) / front + camera.cy;
    const double v1 = camera.fy * (Y + hh) / front + camera.cy;
    int inside = 0, wrong = 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        // Distance of the pixel centre (x, y) to the square's outline; skip the ambiguous.
        const double margin = std::min({x - u0, u1 - x, y - v0, v1 - y});
        if (std::abs(margin) < 0.01) continue;
        const bool expected = margin > 0;
        inside += expected;
        if (is_object(image, x, y) != expected && ++wrong <= 5)
          ADD_FAILURE() << "pixel (" << x << ", " << y << ") should " << (expected ? "" : "not ")
                        << "be covered; square spans u " << u0 << ".." << u1 << ", v " << v0 << ".."
                        << v1;
      }
    }
    EXPECT_GT(inside, 50);
    EXPECT_EQ(wrong, 0);
  }
}

TEST(Render, PrimitiveSizesFollowTheVisualConventions) {
  Renderer renderer;
  const CameraSpec eye = testing::left_eye_spec();
  for (const auto& row : read_table(HEBBSIM_TEST_TABLES "/render_shapes.csv")) {
    SCOPED_TRACE("render_shapes.csv line " + std::to_string(row.line()) + ": " + row.str("shape"));
    Visual v;
    const std::string shape = row.str("shape");
    v.shape = shape == "box"        ? Shape::Box
              : shape == "sphere"   ? Shape::Sphere
              : shape == "cylinder" ? Shape::Cylinder
                                    : Shape::Capsule;
    v.size = {row.num("sx"), row.num("sy"), row.num("sz")};
    v.rgba = kRed;
    v.pose.linear() = Eigen::AngleAxisd(row.num("rot_x_deg") * kPi / 180, Eigen::Vector3d::UnitX())
                          .toRotationMatrix();
    v.pose.translation() = Eigen::Vector3d(0, 0, row.num("Z"));
    const Extent e = object_extent(renderer.render({v}, eye, Eigen::Isometry3d::Identity()));
    EXPECT_NEAR(e.width(), row.num("width_px"), 1.5);
    EXPECT_NEAR(e.height(), row.num("height_px"), 1.5);
    // Centred on the principal point (160, 120), pixel centres at integers.
    EXPECT_NEAR((e.x0 + e.x1) / 2.0, 160, 1.0);
    EXPECT_NEAR((e.y0 + e.y1) / 2.0, 120, 1.0);
  }
}

TEST(Render, ImageRowsRunTopToBottomAndColumnsLeftToRight) {
  Renderer renderer;
  // Camera y is down: a negative Y is above the centre, i.e. in the first rows.
  const Image& image = renderer.render({box_at({-0.1, -0.08, 0.5}, {0.03, 0.03, 0.03}, kRed)},
                                       testing::left_eye_spec(), Eigen::Isometry3d::Identity());
  const Extent e = object_extent(image);
  ASSERT_GT(e.pixels, 0);
  EXPECT_LT(e.x1, 160);
  EXPECT_LT(e.y1, 120);
}

std::vector<Visual> cluttered_scene() {
  std::vector<Visual> scene;
  for (int i = 0; i < 12; ++i) {
    Visual v;
    v.shape = static_cast<Shape>(i % 4);
    v.size = {0.02 + 0.003 * i, 0.03, 0.05 + 0.004 * i};
    v.rgba = {0.1f * (i % 10), 0.6f, 1.0f - 0.07f * i, 1};
    v.pose.linear() = Eigen::AngleAxisd(0.4 * i, Eigen::Vector3d(1, 0.5 * i, -0.3).normalized())
                          .toRotationMatrix();
    v.pose.translation() =
        Eigen::Vector3d(0.05 * (i % 5) - 0.1, 0.04 * (i % 3) - 0.04, 0.4 + 0.03 * i);
    scene.push_back(v);
  }
  return scene;
}

TEST(Render, SameInputsGiveTheSamePixels) {
  const std::vector<Visual> scene = cluttered_scene();
  const CameraSpec eye = testing::left_eye_spec();
  CameraSpec overview = eye;
  overview.name = "overview";
  overview.width = 640, overview.height = 480, overview.fx = overview.fy = 500;
  overview.cx = 320, overview.cy = 240;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.01, -0.02, -0.05);

  Renderer a, b;
  const std::vector<std::uint8_t> first = a.render(scene, eye, pose).rgb;
  const Image& wide = a.render(scene, overview, pose);  // a second size in between
  EXPECT_EQ(wide.width, 640);
  const std::vector<std::uint8_t> again = a.render(scene, eye, pose).rgb;
  const std::vector<std::uint8_t> other = b.render(scene, eye, pose).rgb;
  EXPECT_EQ(first, again);
  EXPECT_EQ(first, other);
  int object_pixels = 0;
  for (size_t i = 0; i + 2 < first.size(); i += 3) object_pixels += first[i] != first[0];
  EXPECT_GT(object_pixels, 1000);  // the scene is really drawn
}

TEST(Render, EachCameraKeepsItsOwnImage) {
  Renderer renderer;
  const CameraSpec eye = testing::left_eye_spec();
  CameraSpec overview = eye;
  overview.name = "overview";
  overview.width = 640, overview.height = 480;
  const Image& eye_image = renderer.render({box_at({0, 0, 0.5}, {0.1, 0.1, 0.1}, kRed)}, eye,
                                           Eigen::Isometry3d::Identity());
  const Image& wide = renderer.render({}, overview, Eigen::Isometry3d::Identity());
  EXPECT_EQ(eye_image.width, 320);
  EXPECT_EQ(wide.width, 640);
  EXPECT_TRUE(is_object(eye_image, 160, 120));
  EXPECT_FALSE(is_object(wide, 320, 240));
}

TEST(Render, NearerObjectsHideFartherOnes) {
  Renderer renderer;
  const Image& image = renderer.render(
      {sphere_at({0, 0, 0.4}, 0.03, {0, 0, 1, 1}), box_at({0, 0, 0.8}, {0.3, 0.3, 0.3}, kRed)},
      testing::left_eye_spec(), Eigen::Isometry3d::Identity());
  const std::uint8_t* centre = image.pixel(160, 120);
  EXPECT_GT(centre[2], 2 * centre[0]);     // the blue sphere in front
  EXPECT_TRUE(is_object(image, 160, 80));  // the red box around it
}

TEST(Render, DrawsTheFacesTowardsTheCameraLitByAmbientAndHeadlight) {
  Renderer renderer;
  // Camera = world frame here; the world light comes from (0.35, -0.25, 1), behind the
  // box's front face (normal -z), so that face gets ambient 0.38 + headlight 0.22 only.
  // Had the culling been reversed, the back face (normal +z) would show, lit by the sun.
  const Image& image = renderer.render({box_at({0, 0, 0.5}, {0.1, 0.1, 0.1}, kRed)},
                                       testing::left_eye_spec(), Eigen::Isometry3d::Identity());
  const std::uint8_t* centre = image.pixel(160, 120);
  EXPECT_NEAR(centre[0], 0.60 * 255, 2);
  EXPECT_EQ(centre[1], 0);
  EXPECT_EQ(centre[2], 0);
}

TEST(Render, AShapeAroundTheCameraDoesNotBlindIt) {
  Renderer renderer;
  // An eye ball around the camera, and a white box around it all (a room).
  const Image& image = renderer.render(
      {sphere_at({0.002, 0, 0.001}, 0.014, {0.97f, 0.97f, 0.97f, 1}),
       box_at({0, 0, 0}, {5, 5, 5}, {1, 1, 1, 1}), box_at({0, 0, 0.5}, {0.05, 0.05, 0.05}, kRed)},
      testing::left_eye_spec(), Eigen::Isometry3d::Identity());
  EXPECT_TRUE(is_object(image, 160, 120));
  EXPECT_EQ(object_extent(image).pixels,
            object_extent(renderer.render({box_at({0, 0, 0.5}, {0.05, 0.05, 0.05}, kRed)},
                                          testing::left_eye_spec(), Eigen::Isometry3d::Identity()))
                .pixels);
  const std::uint8_t* corner = image.pixel(5, 5);
  EXPECT_EQ(corner[0], corner[1]);  // the background, not white walls or the ball
  EXPECT_LT(corner[0], 200);
}

TEST(Render, AFlatBoxIsDrawnLit) {
  Renderer renderer;
  const Image& image = renderer.render({box_at({0, 0, 0.5}, {0.1, 0.1, 0}, kRed)},
                                       testing::left_eye_spec(), Eigen::Isometry3d::Identity());
  EXPECT_NEAR(image.pixel(160, 120)[0], 0.60 * 255, 2);  // as a face-on cube's front face
}

// A table on a floor as scenes/icub_table.yaml builds it (world z up), with a red cube on
// the top, a green sphere under it and maybe a blue cube on the floor.
std::vector<Visual> table_scene(const testing::CsvRow& row) {
  const Rgba wood{0.55f, 0.4f, 0.25f, 1}, grey{0.45f, 0.45f, 0.47f, 1};
  std::vector<Visual> scene{box_at({-0.30, 0, -0.065}, {0.40, 0.70, 0.03}, wood)};
  for (double x : {-0.46, -0.14})
    for (double y : {-0.31, 0.31}) {
      Visual leg;
      leg.shape = Shape::Cylinder;
      leg.size = {0.02, 0.02, 0.52};
      leg.rgba = wood;
      leg.pose.translation() = Eigen::Vector3d(x, y, -0.34);
      scene.push_back(leg);
    }
  scene.push_back(box_at({-0.30, 0, -0.605}, {3, 3, 0.01}, grey));
  scene.push_back(box_at({-0.30, -0.10, -0.03}, {0.04, 0.04, 0.04}, kRed));
  scene.push_back(sphere_at({-0.30, 0.10, -0.40}, 0.05, {0, 0.8f, 0, 1}));
  if (!row.str("floor_cube_x").empty())
    scene.push_back(box_at({row.num("floor_cube_x"), row.num("floor_cube_y"), -0.58},
                           {0.04, 0.04, 0.04}, {0, 0, 1, 1}));
  return scene;
}

// Camera frame from an eye looking at a point, world z up: x right, y down, z forward.
Eigen::Isometry3d looking(const Eigen::Vector3d& eye, const Eigen::Vector3d& at) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d forward = (at - eye).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  pose.linear().col(0) = right;
  pose.linear().col(1) = forward.cross(right);
  pose.linear().col(2) = forward;
  pose.translation() = eye;
  return pose;
}

TEST(Render, SkippingWhatATableTopHidesKeepsEveryPixel) {
  Renderer skipping, drawing_all;
  drawing_all.skip_hidden(false);
  for (const auto& row : read_table(HEBBSIM_TEST_TABLES "/render_occlusion.csv")) {
    SCOPED_TRACE("render_occlusion.csv line " + std::to_string(row.line()) + ": " + row.str("why"));
    const std::vector<Visual> scene = table_scene(row);
    const Eigen::Isometry3d pose = looking({row.num("eye_x"), row.num("eye_y"), row.num("eye_z")},
                                           {row.num("at_x"), row.num("at_y"), row.num("at_z")});
    for (const CameraSpec& camera : {testing::left_eye_spec(), [] {
                                       CameraSpec wide = testing::left_eye_spec();
                                       wide.name = "wide";
                                       wide.width = 640, wide.height = 480;
                                       wide.fx = wide.fy = 420, wide.cx = 320, wide.cy = 240;
                                       return wide;
                                     }()}) {
      SCOPED_TRACE(camera.name);
      const std::vector<std::uint8_t> all = drawing_all.render(scene, camera, pose).rgb;
      const std::vector<std::uint8_t> skipped = skipping.render(scene, camera, pose).rgb;
      size_t differing = 0;
      for (size_t i = 0; i < all.size(); ++i) differing += all[i] != skipped[i];
      EXPECT_EQ(differing, 0u);
      const std::string skips = row.str("skips");
      if (skips == "yes") {
        EXPECT_LT(skipping.triangles_drawn(), drawing_all.triangles_drawn());
      } else if (skips == "no") {
        EXPECT_EQ(skipping.triangles_drawn(), drawing_all.triangles_drawn());
      }
    }
  }
}

TEST(Render, RejectsBadCameras) {
  Renderer renderer;
  CameraSpec bad = testing::left_eye_spec();
  bad.width = 0;
  EXPECT_THROW(renderer.render({}, bad, Eigen::Isometry3d::Identity()), std::invalid_argument);
}

}  // namespace
}  // namespace hebbsim
