// The predictive Hebbian network at the paper's size and larger: one learning step
// (encode, predict, Eq. 3 update) and one prediction step (encode, predict, decode),
// sparse kernel against the dense reference. Arg: pixel counter channels (54 = paper).
#include <benchmark/benchmark.h>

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

}  // namespace

BENCHMARK(BM_LearnSparse)->Arg(54)->Arg(216)->Arg(864);
BENCHMARK(BM_PredictSparse)->Arg(54)->Arg(216)->Arg(864);
BENCHMARK(BM_LearnDense)->Arg(54);
BENCHMARK(BM_PredictDense)->Arg(54);
