// `hebbsim bench render`: rendering the left eye (320 x 240) and counting its pixels, in
// frames per second on one core (llvmpipe in the calling thread), as the pixel counters do
// (render_coloured: only around what can show a coloured pixel) and for the whole image
// (`render_whole_image_fps`, what a video frame costs). The scene is the real
// one (scenes/icub_table.yaml from the working directory, with the task's red cube) when it
// loads, else a stand-in of about the same size; the figure `real_scene` says which.
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <functional>
#include <hebbsim/pixel_counter.hpp>
#include <memory>
#include <string>

#include "bench/bench.hpp"
#include "bench/render_scene.hpp"
#include "render/renderer.hpp"
#include "sim_world.hpp"

namespace hebbsim {
namespace {

Visual primitive(Shape shape, Eigen::Vector3d size, Rgba rgba, Eigen::Vector3d at,
                 double tilt_rad = 0) {
  Visual v;
  v.shape = shape;
  v.size = size;
  v.rgba = rgba;
  v.pose.linear() = Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  v.pose.translation() = at;
  return v;
}

}  // namespace

// World frame: x backward, y right, z up; the robot faces -x.
std::vector<Visual> bench_render_scene() {
  const Rgba white{0.92f, 0.92f, 0.92f, 1}, grey{0.35f, 0.35f, 0.38f, 1},
      black{0.1f, 0.1f, 0.1f, 1};
  std::vector<Visual> scene;
  scene.push_back(
      primitive(Shape::Box, {0.4, 0.7, 0.03}, {0.55f, 0.4f, 0.25f, 1}, {-0.35, 0, -0.095}));
  scene.push_back(primitive(Shape::Box, {0.04, 0.04, 0.04}, {1, 0, 0, 1}, {-0.3, -0.05, -0.06}));
  scene.push_back(primitive(Shape::Sphere, {0.02, 0, 0}, {0, 0.8f, 0, 1}, {-0.4, 0.1, -0.06}));
  scene.push_back(primitive(Shape::Box, {0.12, 0.2, 0.25}, white, {0.0, 0, 0.15}));  // chest
  for (int side : {-1, 1}) {  // two arms: upper arm, forearm, hand, fingers
    const double y = 0.11 * side;
    scene.push_back(primitive(Shape::Sphere, {0.035, 0, 0}, grey, {0, y, 0.24}));
    scene.push_back(primitive(Shape::Capsule, {0.03, 0, 0.15}, white, {-0.02, y, 0.15}, 0.2));
    scene.push_back(primitive(Shape::Sphere, {0.03, 0, 0}, grey, {-0.04, y, 0.06}));
    scene.push_back(primitive(Shape::Capsule, {0.025, 0, 0.14}, white, {-0.12, y, 0.02}, 1.2));
    scene.push_back(primitive(Shape::Box, {0.07, 0.03, 0.05}, black, {-0.21, y, -0.01}));
    for (int f = 0; f < 4; ++f)
      scene.push_back(primitive(Shape::Capsule, {0.006, 0, 0.04}, grey,
                                {-0.26, y - 0.015 + 0.01 * f, -0.01}, 1.57));
  }
  scene.push_back(primitive(Shape::Cylinder, {0.03, 0, 0.08}, grey, {0, 0, 0.31}));  // neck
  scene.push_back(primitive(Shape::Sphere, {0.08, 0, 0}, white, {0, 0, 0.4}));       // head
  return scene;
}

Eigen::Isometry3d bench_eye_pose(double gaze_yaw_rad) {
  // At the left eye, looking forward (-x) and down about 55 degrees: camera z forward,
  // x right (world +y), y down.
  Eigen::Matrix3d look;
  look.col(2) = Eigen::Vector3d(-std::cos(0.95), 0, -std::sin(0.95));  // optical axis
  look.col(0) = Eigen::Vector3d(0, 1, 0);                              // image x
  look.col(1) = look.col(2).cross(look.col(0));                        // image y (down)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      Eigen::AngleAxisd(gaze_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * look;
  pose.translation() = Eigen::Vector3d(-0.06, -0.034, 0.42);
  return pose;
}

namespace {

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// Frames per wall-clock second of `frame` over about two seconds, after a warm-up; and per
// second of this thread's CPU time (all the work runs in it), which other processes on a
// shared machine disturb less.
Figures frames_per_second(const std::function<void(int)>& frame, const std::string& name) {
  for (int i = 0; i < 50; ++i) frame(i);  // shader compilation, buffers
  const double start = seconds_now(), start_cpu = thread_cpu_seconds();
  int frames = 0;
  while (seconds_now() - start < 2.0 || frames < 200) frame(frames++);
  return {{name, frames / (seconds_now() - start)},
          {name + "_cpu", frames / (thread_cpu_seconds() - start_cpu)}};
}

std::unique_ptr<SimWorld> real_world() {
  const std::string scene = "scenes/icub_table.yaml";
  if (!std::filesystem::exists(scene)) return nullptr;
  std::unique_ptr<SimWorld> world = make_world(scene);
  ObjectSpec cube;
  cube.name = "cube";
  cube.pose.translation() = Eigen::Vector3d(-0.30, -0.10, -0.03);  // on the table, in view
  world->add_object(cube);
  world->build();
  world->reset();
  return world;
}

}  // namespace

Figures bench_render() {
  setenv("LP_NUM_THREADS", "0", 1);  // one core: rasterise in this thread (before any context)
  CameraSpec eye;
  eye.name = "left_eye";
  const PixelCounter counter(
      grid_regions(default_small_grid(), default_large_grid(), eye.width, eye.height), eye.width,
      eye.height);
  std::vector<double> counts;
  // The real scene through World (the visuals' poses from the multibody state, drawing,
  // read-back), else the stand-in through a Renderer.
  const std::unique_ptr<SimWorld> world = real_world();
  const std::vector<Visual> scene = world ? std::vector<Visual>{} : bench_render_scene();
  const std::unique_ptr<Renderer> renderer = world ? nullptr : std::make_unique<Renderer>();
  const auto image = [&](bool whole, int i) -> const Image& {
    if (world)
      return whole ? world->render(eye.name) : world->render_coloured(eye.name, counter.rule());
    return renderer->render(scene, eye, bench_eye_pose(0.002 * (i % 50)),
                            whole ? nullptr : &counter.rule());
  };
  Figures figures;
  for (const bool whole : {false, true})
    figures.merge(frames_per_second([&](int i) { counter.count(image(whole, i), counts); },
                                    whole ? "render_whole_image_fps" : "render_fps"));
  figures["real_scene"] = world ? 1 : 0;
  return figures;
}

}  // namespace hebbsim
