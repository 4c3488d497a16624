// Physics speed: 10 s of the arm pushing the cube (20 Hz control), and single control
// ticks with and without contact. Counter physics_rtf = simulated seconds per CPU second.
#include <benchmark/benchmark.h>

#include "bench/physics.hpp"

namespace {

void BM_PushScenario(benchmark::State& state) {
  std::unique_ptr<hebbsim::SimWorld> world =
      hebbsim::make_physics_bench_world(hebbsim::default_scene_file());
  double simulated = 0, cpu = 0;
  for (auto _ : state) {
    const hebbsim::PhysicsRun run = hebbsim::run_physics_scenario(*world);
    simulated += run.simulated_s;
    cpu += run.cpu_s;
  }
  state.counters["physics_rtf"] = simulated / cpu;
}
BENCHMARK(BM_PushScenario)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_ControlTickAtRest(benchmark::State& state) {
  std::unique_ptr<hebbsim::SimWorld> world =
      hebbsim::make_physics_bench_world(hebbsim::default_scene_file());
  for (auto _ : state) world->step(0.05);
  state.counters["physics_rtf"] = benchmark::Counter(0.05 * static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ControlTickAtRest)->Unit(benchmark::kMicrosecond);

}  // namespace
