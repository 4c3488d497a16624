// The predictive Hebbian network at the paper's size and larger: one learning step
// (encode, predict, Eq. 3 update) and one prediction step (encode, predict, decode),
// sparse kernel against the dense reference. Arg: pixel counter channels (54 = paper).
//
// BM_ReadRowsBound is this machine's ceiling for a prediction step: only reading and adding
// the ~900 weight rows (240 floats each) that are active at the paper's size, in runs of five
// consecutive rows as the population codes activate them, the same rows every pass (the best
// case for the caches). No network step can be faster than that.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#include "bench/network.hpp"

namespace {

void run(benchmark::State& state, const char* kernel, bool learn) {
  hebbsim::NetworkBench bench(
      {"predictive_hebbian", kernel, learn, static_cast<int>(state.range(0))});
  for (auto _ : state) bench.step();
  state.counters["afferent_neurons"] = bench.afferent_neurons();
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_LearnSparse(benchmark::State& s) { run(s, "sparse", true); }
void BM_PredictSparse(benchmark::State& s) { run(s, "sparse", false); }
void BM_LearnDense(benchmark::State& s) { run(s, "dense", true); }
void BM_PredictDense(benchmark::State& s) { run(s, "dense", false); }

// Four rows per pass keep y in registers, as the network's kernels do.
inline void add_rows4(float* __restrict y, const float* __restrict r0, const float* __restrict r1,
                      const float* __restrict r2, const float* __restrict r3) {
  constexpr int n = 240;
  for (int i = 0; i < n; ++i) {
    float t = y[i];
    t += r0[i];
    t += r1[i];
    t += r2[i];
    t += r3[i];
    y[i] = t;
  }
}

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void add_rows(float* y, const float* w, const std::int32_t* rows, std::size_t count) {
  const auto row = [&](std::size_t a) { return w + static_cast<std::size_t>(rows[a]) * 240; };
  for (std::size_t a = 0; a + 4 <= count; a += 4)
    add_rows4(y, row(a), row(a + 1), row(a + 2), row(a + 3));
}

void BM_ReadRowsBound(benchmark::State& state) {
  constexpr int kRows = (8 * 35 + 54 * 20) * 3 + 2 * 35, kStride = 240, kRuns = 180;
  std::vector<float> w(static_cast<std::size_t>(kRows) * kStride, 1e-6f), y(kStride);
  std::mt19937 rng(1);
  std::vector<std::int32_t> rows;
  for (int r = 0; r < kRuns; ++r) {
    const std::int32_t first = static_cast<std::int32_t>(rng() % (kRows - 5));
    for (int k = 0; k < 5; ++k) rows.push_back(first + k);
  }
  for (auto _ : state) {
    std::fill(y.begin(), y.end(), 0.0f);
    add_rows(y.data(), w.data(), rows.data(), rows.size());
    benchmark::DoNotOptimize(y.data());
  }
  state.counters["rows"] = static_cast<double>(rows.size());
  state.counters["passes_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(rows.size() * kStride * sizeof(float)));
}

}  // namespace

BENCHMARK(BM_LearnSparse)->Arg(54)->Arg(216)->Arg(864);
BENCHMARK(BM_PredictSparse)->Arg(54)->Arg(216)->Arg(864);
BENCHMARK(BM_LearnDense)->Arg(54);
BENCHMARK(BM_PredictDense)->Arg(54);
BENCHMARK(BM_ReadRowsBound);
