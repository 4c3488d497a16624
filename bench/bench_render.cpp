// Google Benchmark: the eye image (render, count, both) at 320 x 240, one core, in the
// stand-in scene; and World::render of the real scene when run from the repository root
// (scenes/icub_table.yaml).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <hebbsim/pixel_counter.hpp>
#include <memory>

#include "bench/render_scene.hpp"
#include "render/renderer.hpp"
#include "sim_world.hpp"

namespace {

using namespace hebbsim;

Renderer& renderer() {
  static std::unique_ptr<Renderer> instance = [] {
    setenv("LP_NUM_THREADS", "0", 1);  // rasterise in this thread: one core
    return std::make_unique<Renderer>();
  }();
  return *instance;
}

CameraSpec eye() {
  CameraSpec spec;
  spec.name = "left_eye";
  return spec;
}

void BM_RenderEye(benchmark::State& state) {
  const std::vector<Visual> scene = bench_render_scene();
  int i = 0;
  for (auto _ : state) {
    const Image& image = renderer().render(scene, eye(), bench_eye_pose(0.002 * (i++ % 50)));
    benchmark::DoNotOptimize(image.rgb.data());
  }
  state.counters["fps"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderEye)->Unit(benchmark::kMicrosecond);

void BM_CountPixels(benchmark::State& state) {
  const Image image = renderer().render(bench_render_scene(), eye(), bench_eye_pose(0));
  const PixelCounter counter(grid_regions(default_small_grid(), default_large_grid(), 320, 240),
                             320, 240);
  std::vector<double> counts;
  for (auto _ : state) {
    counter.count(image, counts);
    benchmark::DoNotOptimize(counts.data());
  }
}
BENCHMARK(BM_CountPixels)->Unit(benchmark::kMicrosecond);

void BM_RenderAndCount(benchmark::State& state) {
  const std::vector<Visual> scene = bench_render_scene();
  const PixelCounter counter(grid_regions(default_small_grid(), default_large_grid(), 320, 240),
                             320, 240);
  std::vector<double> counts;
  int i = 0;
  for (auto _ : state) {
    counter.count(renderer().render(scene, eye(), bench_eye_pose(0.002 * (i++ % 50))), counts);
    benchmark::DoNotOptimize(counts.data());
  }
  state.counters["fps"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderAndCount)->Unit(benchmark::kMicrosecond);

void BM_RealSceneEyeAndCount(benchmark::State& state) {
  renderer();  // sets LP_NUM_THREADS before the world's renderer exists
  const std::string scene = "scenes/icub_table.yaml";
  if (!std::filesystem::exists(scene)) {
    state.SkipWithError("run from the repository root to load scenes/icub_table.yaml");
    return;
  }
  std::unique_ptr<SimWorld> world = make_world(scene);
  ObjectSpec cube;
  cube.name = "cube";
  cube.pose.translation() = Eigen::Vector3d(-0.30, -0.10, -0.03);
  world->add_object(cube);
  world->build();
  world->reset();
  const PixelCounter counter(grid_regions(default_small_grid(), default_large_grid(), 320, 240),
                             320, 240);
  std::vector<double> counts;
  for (auto _ : state) {
    counter.count(world->render("left_eye"), counts);
    benchmark::DoNotOptimize(counts.data());
  }
  state.counters["fps"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RealSceneEyeAndCount)->Unit(benchmark::kMicrosecond);

}  // namespace
