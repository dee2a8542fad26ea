// The voxel index's per-point passes: every build this CPU runs against definitions written out
// here (floor of the scaled offset, runs of equal key and slot, a stable sort by run, brute-force
// bounds), on clouds with NaN and infinite coordinates, slots past kMaxSlots and every tail length.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "cloud/index_pass.hpp"
#include "cloud/spatial_index.hpp"
#include "core/rng.hpp"
#include "core/simd.hpp"

namespace pcavr::cloud {
namespace {

std::vector<detail::IndexPassFns> builds() {
  std::vector<detail::IndexPassFns> out;
  for (const auto& [level, fn] : runnable_kernels(detail::index_pass_baseline(), detail::index_pass_avx2(), detail::index_pass_avx512()))
    out.push_back(fn);
  return out;
}

// An organised-looking cloud: rows of points along x a few mm apart, so neighbours share cells,
// with holes (NaN), single non-finite coordinates, and slots of which some are past kMaxSlots.
struct Cloud {
  std::vector<float> p;  // x, y, z per point
  std::vector<std::uint8_t> slot;
};
Cloud make_cloud(std::size_t n, std::uint64_t seed) {
  Rng rng = make_rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Cloud c;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::uint8_t s = 0;
  for (std::size_t i = 0; i < n; ++i) {
    float q[3] = {-0.4f + 0.003f * static_cast<float>(i % 97), 0.2f + 0.01f * static_cast<float>(i / 97), 0.8f + 0.02f * u(rng)};
    const float r = u(rng);
    if (r < 0.06f) q[0] = q[1] = q[2] = nan;
    else if (r < 0.07f) q[static_cast<int>(u(rng) * 2.99f)] = u(rng) < 0.5f ? nan : (u(rng) < 0.5f ? inf : -inf);
    else if (r < 0.075f) q[0] = 0.0f, q[1] = -0.0f;  // signed zeros
    c.p.insert(c.p.end(), q, q + 3);
    if (u(rng) < 0.1f) s = static_cast<std::uint8_t>(u(rng) < 0.2f ? kMaxSlots + static_cast<int>(u(rng) * 50) : u(rng) * 6);
    c.slot.push_back(s);
  }
  return c;
}

bool finite3(const float* q) { return std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2]); }

TEST(IndexPass, EveryBuildGivesTheDefinedBoundsKeysAndSegmentsOnEveryTailLength) {
  const auto fns = builds();
  const float origin[3] = {-0.43f, 0.17f, 0.79f}, inv_cell = 1.0f / 0.02f;
  int compared = 0;
  for (std::size_t n : {0, 1, 2, 15, 16, 17, 31, 33, 47, 64, 65, 127, 500, 512, 1000}) {
    const Cloud c = make_cloud(n, 11 + n);
    for (const bool with_slots : {true, false}) {
      const std::uint8_t* S = with_slots ? c.slot.data() : nullptr;
      // Definitions.
      float lo[3] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max(), std::numeric_limits<float>::max()};
      float hi[3] = {-lo[0], -lo[1], -lo[2]};
      std::size_t finite = 0;
      int max_slot = 0;
      std::vector<std::uint64_t> key(n, detail::kNoKey);
      for (std::size_t i = 0; i < n; ++i) {
        const float* q = &c.p[3 * i];
        if (!finite3(q)) continue;
        ++finite;
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], q[k]), hi[k] = std::max(hi[k], q[k]);
        const int s = S ? S[i] : 0;
        if (s >= kMaxSlots) continue;
        max_slot = std::max(max_slot, s);
        long cell[3];
        for (int k = 0; k < 3; ++k)
          cell[k] = std::clamp(static_cast<long>(std::floor((q[k] - origin[k]) * inv_cell)), 0L, detail::kMaxCellCoord);
        key[i] = static_cast<std::uint64_t>(cell[0]) << 42 | static_cast<std::uint64_t>(cell[1]) << 21 | static_cast<std::uint64_t>(cell[2]);
      }
      for (const auto& f : fns) {
        detail::CloudBounds b;
        f.bounds(c.p.data(), S, kMaxSlots, n, b);
        EXPECT_EQ(b.finite, finite) << n;
        EXPECT_EQ(b.max_slot, max_slot) << n;
        for (int k = 0; k < 3; ++k) EXPECT_TRUE(b.lo[k] == lo[k] && b.hi[k] == hi[k]) << n << " axis " << k;
        std::vector<std::uint64_t> got(n + 1, 7), start((n + 63) / 64 + 1, 7), cont((n + 63) / 64 + 1, 7);
        f.keys(c.p.data(), S, kMaxSlots, n, origin, inv_cell, got.data(), start.data(), cont.data());
        for (std::size_t i = 0; i < n; ++i) {
          ASSERT_EQ(got[i], key[i]) << "n " << n << " point " << i;
          const bool continues = key[i] != detail::kNoKey && i > 0 && key[i] == key[i - 1] && (!S || S[i] == S[i - 1]);
          const bool starts = key[i] != detail::kNoKey && !continues;
          ASSERT_EQ((cont[i / 64] >> (i % 64)) & 1u, continues ? 1u : 0u) << "n " << n << " point " << i;
          ASSERT_EQ((start[i / 64] >> (i % 64)) & 1u, starts ? 1u : 0u) << "n " << n << " point " << i;
        }
        for (std::size_t i = n; i < 64 * ((n + 63) / 64); ++i) {
          EXPECT_EQ((cont[i / 64] | start[i / 64]) >> (i % 64) & 1u, 0u) << "bit past the end, n " << n;
        }
        EXPECT_EQ(got[n], 7u) << "written past the end, n " << n;
        ++compared;
      }
    }
  }
  std::printf("index pass builds: %zu, clouds compared: %d\n", fns.size(), compared);
}

TEST(IndexPass, ScatterIsAStableSortByRunAndBoxesAreTheBruteForceBoundsOfRunsAndGroups) {
  const auto fns = builds();
  const std::size_t n = 1203;
  const Cloud c = make_cloud(n, 5);
  // Segments of 1..40 points over the finite points, runs drawn from 9 (some left empty).
  Rng rng = make_rng(6);
  std::uniform_int_distribution<std::uint32_t> len(1, 40), run_of(0, 8);
  std::vector<detail::RunSegment> seg;
  std::vector<std::uint32_t> count(10, 0);
  for (std::uint32_t i = 0; i < n;) {
    const std::uint32_t m = std::min<std::uint32_t>(len(rng), static_cast<std::uint32_t>(n) - i);
    std::uint32_t r = run_of(rng);
    if (r == 4) r = 7;  // run 4 stays empty
    seg.push_back({i, m, r});
    count[r + 1] += m;
    i += m + (len(rng) % 3);  // and some points are in no segment
  }
  std::vector<std::uint32_t> begin(count.size());
  for (std::size_t r = 1; r < count.size(); ++r) begin[r] = begin[r - 1] + count[r];
  const std::uint32_t total = begin.back();
  // Definition: points in run order, each run's in input order.
  std::vector<std::uint32_t> want;
  for (std::uint32_t r = 0; r < 9; ++r)
    for (const auto& g : seg)
      if (g.run == r)
        for (std::uint32_t k = 0; k < g.size; ++k) want.push_back(g.begin + k);
  std::vector<std::uint32_t> group_begin(10);
  for (std::size_t r = 0; r < 9; ++r) group_begin[r + 1] = group_begin[r] + (count[r + 1] + detail::kBoxGroup - 1) / detail::kBoxGroup;
  for (const auto& f : fns) {
    std::vector<float> x(total), y(total), z(total);
    std::vector<std::uint32_t> idx(total), fill(begin.begin(), begin.end() - 1);
    float* xyz[3] = {x.data(), y.data(), z.data()};
    f.scatter(c.p.data(), n, seg.data(), seg.size(), fill.data(), xyz, idx.data());
    ASSERT_EQ(idx, want);
    for (std::size_t r = 0; r < 9; ++r) EXPECT_EQ(fill[r], begin[r + 1]) << r;
    for (std::uint32_t j = 0; j < total; ++j)
      ASSERT_EQ(std::memcmp(&x[j], &c.p[3 * idx[j]], 4) | std::memcmp(&y[j], &c.p[3 * idx[j] + 1], 4) | std::memcmp(&z[j], &c.p[3 * idx[j] + 2], 4), 0) << j;
    // Boxes over coordinates as the index sorts them (finite; the NaN ones replaced here).
    for (std::uint32_t j = 0; j < total; ++j)
      for (float* a : xyz)
        if (!std::isfinite(a[j])) a[j] = 0.001f * static_cast<float>(j % 13);
    std::vector<float> glo[3], ghi[3];
    for (int k = 0; k < 3; ++k) glo[k].assign(group_begin.back(), -1), ghi[k].assign(group_begin.back(), -1);
    std::vector<float> box(6 * 9, 42.0f);
    float* lo[3] = {glo[0].data(), glo[1].data(), glo[2].data()};
    float* hi[3] = {ghi[0].data(), ghi[1].data(), ghi[2].data()};
    const float* cxyz[3] = {x.data(), y.data(), z.data()};
    f.boxes(cxyz, begin.data(), group_begin.data(), 9, lo, hi, box.data());
    for (std::size_t r = 0; r < 9; ++r) {
      if (begin[r] == begin[r + 1]) {
        EXPECT_EQ(box[6 * r], 42.0f) << "an empty run's box is left alone";
        continue;
      }
      for (int k = 0; k < 3; ++k) {
        const float* a = cxyz[k];
        EXPECT_EQ(box[6 * r + k], *std::min_element(a + begin[r], a + begin[r + 1])) << r;
        EXPECT_EQ(box[6 * r + 3 + k], *std::max_element(a + begin[r], a + begin[r + 1])) << r;
        for (std::uint32_t g = group_begin[r], j = begin[r]; g < group_begin[r + 1]; ++g, j += detail::kBoxGroup) {
          const std::uint32_t e = std::min(begin[r + 1], j + detail::kBoxGroup);
          EXPECT_EQ(glo[k][g], *std::min_element(a + j, a + e)) << r << " group " << g;
          EXPECT_EQ(ghi[k][g], *std::max_element(a + j, a + e)) << r << " group " << g;
        }
      }
    }
  }
}

}  // namespace
}  // namespace pcavr::cloud
