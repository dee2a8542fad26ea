// The implicit-surface kernel builds (baseline SSE2, AVX2, AVX-512) against each other and
// against a scalar double-precision oracle of paper 000 eq. (3)-(7).
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "cloud/spatial_index.hpp"
#include "core/rng.hpp"
#include "core/simd.hpp"
#include "haptics/implicit_surface.hpp"
#include "haptics/surface_kernel.hpp"

namespace pcavr::haptics {
namespace {

struct PointRun {
  std::vector<float> x, y, z;
};

PointRun random_run(std::size_t n, std::uint64_t seed) {
  Rng rng = make_rng(seed);
  std::uniform_real_distribution<float> u(-0.06f, 0.06f);
  PointRun r;
  for (std::size_t i = 0; i < n; ++i) r.x.push_back(0.3f + u(rng)), r.y.push_back(-0.1f + u(rng)), r.z.push_back(0.05f + u(rng));
  return r;
}

detail::SurfaceLanes empty_lanes() {
  detail::SurfaceLanes a{};  // all sums zero
  for (int l = 0; l < detail::kSurfaceLanes; ++l)
    for (int k = 0; k < 3; ++k) a.lo[k][l] = 3e38f, a.hi[k][l] = -3e38f;
  return a;
}

std::vector<detail::AccumulateFn> kernels_this_cpu_runs() {
  std::vector<detail::AccumulateFn> k;
  for (const auto& [level, fn] : runnable_kernels(detail::accumulate_baseline(), detail::accumulate_avx2(), detail::accumulate_avx512()))
    k.push_back(fn);
  return k;
}

TEST(SurfaceKernel, EveryBuildGivesBitIdenticalLanes) {
  const auto kernels = kernels_this_cpu_runs();
  std::printf("kernel builds this CPU runs: %zu (in use: %s)\n", kernels.size(), surface_kernel_name().c_str());
  const float q[3] = {0.31f, -0.09f, 0.06f};
  for (const std::size_t n : {1u, 3u, 4u, 7u, 8u, 15u, 16u, 17u, 33u, 100u, 1000u}) {
    const PointRun r = random_run(n, n);
    for (const bool filter : {false, true})
      for (const bool precise : {false, true}) {
        std::vector<detail::SurfaceLanes> out;
        for (const auto k : kernels) {
          detail::SurfaceLanes a = empty_lanes();
          // Two calls, as a query adds run after run.
          k(a, q, 1.0f / 0.05f, filter, 0.04f * 0.04f, precise, r.x.data(), r.y.data(), r.z.data(), n / 2);
          k(a, q, 1.0f / 0.05f, filter, 0.04f * 0.04f, precise, r.x.data() + n / 2, r.y.data() + n / 2, r.z.data() + n / 2, n - n / 2);
          out.push_back(a);
        }
        for (std::size_t i = 1; i < out.size(); ++i)
          EXPECT_EQ(std::memcmp(&out[0], &out[i], sizeof(detail::SurfaceLanes)), 0)
              << "n " << n << " filter " << filter << " precise " << precise << " build " << i;
      }
  }
}

TEST(SurfaceKernel, TotalsMatchADoublePrecisionOracle) {
  const Eigen::Vector3f q(0.31f, -0.09f, 0.06f);
  const double R = 0.05;
  const float r = 0.04f;
  const PointRun run = random_run(777, 9);
  for (const SumPrecision precision : {SumPrecision::kExact, SumPrecision::kFast}) {
  SurfaceAccumulator acc(q, R, precision);
  acc.add_within(r * r, run.x.data(), run.y.data(), run.z.data(), 500);
  acc.add_within(r * r, run.x.data() + 500, run.y.data() + 500, run.z.data() + 500, 277);
  const SurfaceSums s = acc.totals();
  // Oracle: the same neighbour set (cloud::within_radius) and eq. (3)-(7) in double.
  double w = 0;
  Vec3 wr = Vec3::Zero(), lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  std::uint32_t n = 0;
  for (std::size_t i = 0; i < run.x.size(); ++i) {
    if (!cloud::within_radius(run.x[i], run.y[i], run.z[i], q, r * r)) continue;
    const Vec3 d = Vec3(run.x[i], run.y[i], run.z[i]) - q.cast<double>();
    const double wi = wendland_weight(d.norm(), R);
    w += wi;
    wr += wi * d;
    lo = lo.cwiseMin(Vec3(run.x[i], run.y[i], run.z[i]));
    hi = hi.cwiseMax(Vec3(run.x[i], run.y[i], run.z[i]));
    ++n;
  }
  ASSERT_GT(n, 50u);
  EXPECT_EQ(s.n, n);
  EXPECT_NEAR(s.w, w, 1e-5 * w);
  EXPECT_NEAR((s.w_rel - wr).norm(), 0, 1e-5 * wr.norm() + 1e-9 * w);
  EXPECT_NEAR((s.lo_m.cast<double>() - lo).norm(), 0, 1e-7);
  EXPECT_NEAR((s.hi_m.cast<double>() - hi).norm(), 0, 1e-7);
  // The weighted centre (eq. 5) agrees to a few nanometres, exactly summed to far less.
  EXPECT_NEAR((s.w_rel / s.w - wr / w).norm(), 0, precision == SumPrecision::kExact ? 1e-9 : 1e-8);
  }
}

TEST(SurfaceKernel, ExactSumsDoNotDependOnHowTheRunsAreSplit) {
  const Eigen::Vector3f q(0.31f, -0.09f, 0.06f);
  const PointRun run = random_run(999, 10);
  const auto sums = [&](std::size_t piece, SumPrecision precision) {
    SurfaceAccumulator acc(q, 0.05, precision);
    for (std::size_t i = 0; i < run.x.size(); i += piece)
      acc.add_within(0.04f * 0.04f, run.x.data() + i, run.y.data() + i, run.z.data() + i, std::min(piece, run.x.size() - i));
    return acc.totals();
  };
  const SurfaceSums whole = sums(999, SumPrecision::kExact);
  for (const std::size_t piece : {1u, 7u, 16u, 100u}) {
    const SurfaceSums s = sums(piece, SumPrecision::kExact);
    EXPECT_EQ(s.n, whole.n);
    EXPECT_NEAR(s.w, whole.w, 1e-13 * whole.w);
    EXPECT_NEAR((s.w_rel - whole.w_rel).norm(), 0, 1e-13 * whole.w_rel.norm());
    // The fast sums are within float rounding.
    const SurfaceSums f = sums(piece, SumPrecision::kFast);
    EXPECT_NEAR(f.w, whole.w, 1e-6 * whole.w);
  }
}

TEST(SurfaceKernel, EmptyAndMaskedOutRunsAddNothing) {
  SurfaceAccumulator acc(Eigen::Vector3f(0, 0, 0), 0.05);
  const float x[] = {1.0f, 2.0f}, y[] = {0, 0}, z[] = {0, 0};
  acc.add(x, y, z, 0);
  acc.add_within(0.01f, x, y, z, 2);  // both beyond 0.1 m
  const SurfaceSums s = acc.totals();
  EXPECT_EQ(s.n, 0u);
  EXPECT_EQ(s.w, 0.0);
  EXPECT_FALSE(surface_from_sums(s, Vec3::Zero()).valid);
}

}  // namespace
}  // namespace pcavr::haptics
