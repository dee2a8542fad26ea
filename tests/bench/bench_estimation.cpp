// BM_EstimatorUpdate/<method>: one 1 kHz sample's estimator update (target <= 1 us for EWRLS and
// affRLS); BM_BslsUpdate/<N>: block-wise sliding LS cost against its window length N.
// Run: build/tests/bench/bench_estimation [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include "bench/bench_main.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/rng.hpp"
#include "estimation/affrls.hpp"
#include "estimation/bsls.hpp"
#include "estimation/ewrls.hpp"

namespace {

using pcavr::Vec3;
namespace est = pcavr::estimation;

// 4096 noisy multi-sine samples (with a stiffness step halfway) cycled through by the benchmarks.
struct Samples {
  std::vector<Vec3> phi;
  std::vector<double> y;
  Samples() {
    pcavr::Rng rng = pcavr::make_rng(1);
    std::normal_distribution<double> g(0, 0.05);
    for (int n = 0; n < 4096; ++n) {
      const double t = n / 1000.0, w1 = 2 * std::numbers::pi * 0.7, w2 = 2 * std::numbers::pi * 3.7;
      const Vec3 p(-0.004 * w1 * w1 * std::sin(w1 * t) - 0.001 * w2 * w2 * std::sin(w2 * t),
                   0.004 * w1 * std::cos(w1 * t) + 0.001 * w2 * std::cos(w2 * t),
                   0.01 + 0.004 * std::sin(w1 * t) + 0.001 * std::sin(w2 * t));
      phi.push_back(p);
      y.push_back(Vec3(1.0, 10.0, n < 2048 ? 300.0 : 3000.0).dot(p) + g(rng));
    }
  }
};
const Samples& samples() {
  static const Samples s;
  return s;
}

template <class Est>
void run(benchmark::State& state, Est& est) {
  const Samples& s = samples();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(est.update(s.phi[i], s.y[i]));
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_EstimatorUpdate_ewrls(benchmark::State& state) {
  est::Ewrls e(est::EwrlsSettings{});
  run(state, e);
}
void BM_EstimatorUpdate_affrls(benchmark::State& state) {
  est::AffrlsSettings s;
  s.window = static_cast<int>(state.range(0));
  est::Affrls e(s);
  run(state, e);
}
void BM_EstimatorUpdate_bsls(benchmark::State& state) {
  est::Bsls e(est::BslsSettings{});
  run(state, e);
}
void BM_BslsUpdate(benchmark::State& state) {
  est::BslsSettings s;
  s.window = static_cast<int>(state.range(0));
  est::Bsls e(s);
  run(state, e);
  state.SetComplexityN(state.range(0));
}

BENCHMARK(BM_EstimatorUpdate_ewrls)->Name("BM_EstimatorUpdate/ewrls");
BENCHMARK(BM_EstimatorUpdate_affrls)->Name("BM_EstimatorUpdate/affrls")->Arg(10);  // L = 10 (shipped scenario)
BENCHMARK(BM_EstimatorUpdate_affrls)->Name("BM_EstimatorUpdate/affrls_L")->Arg(50)->Arg(200);
BENCHMARK(BM_EstimatorUpdate_bsls)->Name("BM_EstimatorUpdate/bsls");  // N = 100 (shipped scenario)
BENCHMARK(BM_BslsUpdate)->RangeMultiplier(4)->Range(16, 4096)->Complexity(benchmark::oN);

}  // namespace

PCAVR_BENCHMARK_MAIN()
