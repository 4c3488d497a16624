// Composed video frames and the video file: a written video decodes with OpenCV, has one
// frame per tick of its duration, and shows the cube where the eye saw it.
#include <gtest/gtest.h>

#include <boost/filesystem.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <hebbsim/pixel_counter.hpp>
#include <iterator>
#include <opencv2/videoio.hpp>

#include "render/video.hpp"
#include "rendered_world.hpp"

namespace hebbsim {
namespace {

using testing::box_at;

constexpr int kOverviewWidth = 640, kOverviewHeight = 480;

class Video : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (boost::filesystem::temp_directory_path() /
            boost::filesystem::unique_path("hebbsim-video-%%%%%%"))
               .string();
    boost::filesystem::create_directories(dir_);
    CameraSpec overview;
    overview.name = "overview";
    overview.width = kOverviewWidth, overview.height = kOverviewHeight;
    overview.fx = overview.fy = 500, overview.cx = 320, overview.cy = 240;
    // From the upper right, looking at the eye's view volume.
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(-0.6, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                    Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
    pose.translation() = Eigen::Vector3d(0.5, -0.3, 0.0);
    world_.add_camera(overview, pose);
    world_.scene.push_back(box_at({0, 0.12, 0.6}, {0.8, 0.02, 0.5}, {0.55f, 0.4f, 0.25f, 1}));
    world_.scene.push_back(box_at({0, 0, 0.6}, {0.04, 0.04, 0.04}, {1, 0, 0, 1}));
  }
  void TearDown() override { boost::filesystem::remove_all(dir_); }

  // The cube's image centre in the eye at frame i: it slides from left to right.
  static double cube_u(int i, int frames) { return 80 + 160.0 * i / (frames - 1); }
  static constexpr double kCubeV = 150;

  Image frame(int i, int frames, const Hud& hud) {
    const CameraSpec eye = testing::left_eye_spec();
    const double z = 0.6;
    world_.scene.back().pose.translation() = Eigen::Vector3d(
        (cube_u(i, frames) - eye.cx) * z / eye.fx, (kCubeV - eye.cy) * z / eye.fy, z);
    return compose(hud);
  }

  // The frame of the world as it is, with the counters' boxes on the eye.
  Image compose(const Hud& hud, Image frame = {}) {
    const Image eye_image = world_.render("left_eye");
    counter_.count(eye_image, counts_);
    Overlay overlay;
    add_counter_boxes(overlay, "left_eye", counter_, counts_);
    compose_frame(world_.render("overview"), eye_image, "left_eye", overlay, hud, frame);
    return frame;
  }

  testing::RenderedWorld world_;
  PixelCounter counter_{grid_regions(default_small_grid(), default_large_grid(), 320, 240), 320,
                        240};
  std::vector<double> counts_;
  std::string dir_;
};

bool reddish(const cv::Vec3b& bgr) { return bgr[2] > 120 && bgr[1] < 80 && bgr[0] < 80; }

// Of the 11 x 11 pixels around (x, y).
int reddish_around(const cv::Mat& bgr, int x, int y) {
  int n = 0;
  for (int dy = -5; dy <= 5; ++dy)
    for (int dx = -5; dx <= 5; ++dx) n += reddish(bgr.at<cv::Vec3b>(y + dy, x + dx));
  return n;
}

TEST_F(Video, ComposedFramesHaveTheViewsAndAHud) {
  Hud hud;
  hud.time_s = 1.5, hud.time_limit_s = 10, hud.takeover_s = 4;
  hud.badges = {{"TEACHER", {0.3f, 0.5f, 1, 1}}};
  hud.gauges = {{"RMSE 3.20 deg/s", 0.32, {0.9f, 0.8f, 0.2f, 1}}};
  const Image teacher = frame(0, 2, hud);
  EXPECT_EQ(teacher.width, kOverviewWidth + 2 * 320);
  EXPECT_EQ(teacher.height, kOverviewHeight + 96);
  hud.badges = {{"ROBOT", {1, 0.6f, 0.2f, 1}}};
  hud.success = true;
  const Image robot = frame(0, 2, hud);
  ASSERT_EQ(robot.rgb.size(), teacher.rgb.size());
  // The views are the same; only the HUD strip differs.
  const size_t views = 3u * teacher.width * kOverviewHeight;
  EXPECT_TRUE(std::equal(teacher.rgb.begin(), teacher.rgb.begin() + views, robot.rgb.begin()));
  EXPECT_FALSE(
      std::equal(teacher.rgb.begin() + views, teacher.rgb.end(), robot.rgb.begin() + views));
}

TEST_F(Video, ComposingIntoAReusedFrameGivesTheSamePixels) {
  Hud hud;
  hud.gauges = {{"RMSE 1.00 deg/s", 0.1, {0.2f, 0.8f, 0.3f, 1}}};
  const Image first = frame(0, 3, hud);
  Image reused = frame(2, 3, hud);  // other content first, then overwritten in place
  const CameraSpec eye = testing::left_eye_spec();
  const double z = 0.6;
  world_.scene.back().pose.translation() =
      Eigen::Vector3d((cube_u(0, 3) - eye.cx) * z / eye.fx, (kCubeV - eye.cy) * z / eye.fy, z);
  reused = compose(hud, std::move(reused));
  EXPECT_EQ(reused.width, first.width);
  EXPECT_EQ(reused.height, first.height);
  EXPECT_TRUE(reused.rgb == first.rgb);
}

TEST_F(Video, WrittenVideoDecodesWithTheExpectedFramesAndShowsTheCube) {
  const double fps = 10, duration_s = 2.0;
  const int frames = static_cast<int>(std::lround(fps * duration_s));
  const std::string path = dir_ + "/attempt.mp4";
  int width = 0, height = 0;
  {
    VideoWriter writer(path, fps);
    Hud hud;
    hud.time_limit_s = duration_s;
    for (int i = 0; i < frames; ++i) {
      hud.time_s = i / fps;
      const Image f = frame(i, frames, hud);
      width = f.width, height = f.height;
      writer.write(f);
    }
    EXPECT_EQ(writer.frames(), frames);
    EXPECT_FALSE(std::filesystem::exists(path));  // until close(), only the partial file
    writer.close();
    EXPECT_FALSE(std::filesystem::exists(writer.partial_path()));
  }
  cv::VideoCapture capture(path);
  ASSERT_TRUE(capture.isOpened());
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_COUNT), frames);
  EXPECT_NEAR(capture.get(cv::CAP_PROP_FPS), fps, 1e-6);
  int decoded = 0;
  for (cv::Mat bgr; capture.read(bgr); ++decoded) {
    SCOPED_TRACE("frame " + std::to_string(decoded));
    ASSERT_EQ(bgr.cols, width);
    ASSERT_EQ(bgr.rows, height);
    // The eye panel sits right of the overview, enlarged 2x.
    const int x = kOverviewWidth + static_cast<int>(2 * cube_u(decoded, frames));
    const int mirror = kOverviewWidth + static_cast<int>(2 * (320 - cube_u(decoded, frames)));
    const int y = static_cast<int>(2 * kCubeV);
    // Mostly red (region outlines may cross the patch).
    EXPECT_GE(reddish_around(bgr, x, y), 80);
    if (std::abs(mirror - x) > 60) {
      EXPECT_EQ(reddish_around(bgr, mirror, y), 0);
    }
    // The overview shows the cube too.
    int overview_red = 0;
    for (int r = 0; r < kOverviewHeight; r += 2)
      for (int c = 0; c < kOverviewWidth; c += 2) overview_red += reddish(bgr.at<cv::Vec3b>(r, c));
    EXPECT_GT(overview_red, 10);
  }
  EXPECT_EQ(decoded, frames);
}

TEST_F(Video, NotClosedLeavesThePathAsItWas) {
  const std::string path = dir_ + "/kept.mp4";
  std::ofstream(path) << "an earlier video";
  std::string partial;
  {
    VideoWriter writer(path, 20);
    writer.write(frame(0, 2, Hud{}));
    partial = writer.partial_path();
  }  // destroyed without close(): as in a run that failed
  EXPECT_EQ(partial, dir_ + "/kept.partial.mp4");
  EXPECT_TRUE(std::filesystem::exists(partial));
  std::ifstream in(path);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "an earlier video");
}

TEST_F(Video, RejectsFramesOfAnotherSize) {
  VideoWriter writer(dir_ + "/bad.mp4", 20);
  writer.write(frame(0, 2, Hud{}));
  Image small;
  small.width = 64, small.height = 48;
  small.rgb.assign(3 * 64 * 48, 0);
  EXPECT_THROW(writer.write(small), std::invalid_argument);
}

TEST_F(Video, PngRoundTrips) {
  const Image& eye = world_.render("left_eye");
  write_image(dir_ + "/eye.png", eye);
  const Image back = read_image(dir_ + "/eye.png");
  EXPECT_EQ(back.width, eye.width);
  EXPECT_EQ(back.rgb, eye.rgb);
  EXPECT_THROW(read_image(dir_ + "/missing.png"), std::runtime_error);
}

}  // namespace
}  // namespace hebbsim
