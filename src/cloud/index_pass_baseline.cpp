// The voxel index's per-point passes in plain C++ (the reference for the vector builds); see
// index_pass.hpp.
#include <algorithm>
#include <cmath>
#include <limits>

#include "cloud/index_pass.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pcavr::cloud::detail {
namespace {

// x - x is 0 for a finite x and NaN otherwise: one test for the three coordinates.
bool all_finite(const float* p) { return (p[0] - p[0]) + (p[1] - p[1]) + (p[2] - p[2]) == 0.0f; }

// The running values live in locals: stores through `b` could alias the points, and would make
// the compiler reload them every point.
void bounds(const float* p, const std::uint8_t* slot, int slot_limit, std::size_t n, CloudBounds& b) {
  float lo0 = std::numeric_limits<float>::max(), lo1 = lo0, lo2 = lo0, hi0 = -lo0, hi1 = hi0, hi2 = hi0;
  std::size_t finite = 0;
  int max_slot = 0;
  for (std::size_t i = 0; i < n; ++i, p += 3) {
    if (!all_finite(p)) continue;
    lo0 = std::min(lo0, p[0]), lo1 = std::min(lo1, p[1]), lo2 = std::min(lo2, p[2]);
    hi0 = std::max(hi0, p[0]), hi1 = std::max(hi1, p[1]), hi2 = std::max(hi2, p[2]);
    ++finite;
    if (slot && slot[i] < slot_limit) max_slot = std::max<int>(max_slot, slot[i]);
  }
  b = {{lo0, lo1, lo2}, {hi0, hi1, hi2}, finite, max_slot};
}

template <bool kSlots>
void keys_of(const float* p, const std::uint8_t* slot, unsigned slot_limit, std::size_t n, const float* origin_m, float inv_cell,
             std::uint64_t* key, std::uint64_t* start, std::uint64_t* cont) {
  const float top = static_cast<float>(kMaxCellCoord);
  const float o0 = origin_m[0], o1 = origin_m[1], o2 = origin_m[2];
  // g >= 0 after the clamp, so truncation is floor. The key is computed for every point and then
  // chosen; on x86-64 the three coordinates go through one SSE register, whose min and max also
  // take a NaN to 0 (GCC makes branches of std::min and std::max here). The same values either way.
#if defined(__SSE2__)
  const __m128 o = _mm_setr_ps(o0, o1, o2, 0.0f), inv = _mm_set1_ps(inv_cell), top4 = _mm_set1_ps(top);
#else
  const auto cell = [&](float v, float o) {
    const float g = (v - o) * inv_cell;
    return g == g ? static_cast<std::uint64_t>(static_cast<std::int32_t>(std::min(std::max(g, 0.0f), top))) : std::uint64_t{0};
  };
#endif
  std::uint64_t prev_key = kNoKey;
  unsigned prev_slot = 0;
  for (std::size_t w0 = 0; w0 < n; w0 += 64) {
    const std::size_t m = std::min<std::size_t>(64, n - w0);
    std::uint64_t starts = 0, conts = 0;
    for (std::size_t j = 0; j < m; ++j) {
      const float* q = p + 3 * (w0 + j);
      const unsigned s = kSlots ? slot[w0 + j] : 0u;
#if defined(__SSE2__)
      // x, y, z in one register (the fourth lane, the next point's x, is ignored; the last point
      // of the call is loaded without reading past it).
      const __m128 v = w0 + j + 1 < n ? _mm_loadu_ps(q) : _mm_setr_ps(q[0], q[1], q[2], 0.0f);
      const __m128 g = _mm_min_ps(_mm_max_ps(_mm_mul_ps(_mm_sub_ps(v, o), inv), _mm_setzero_ps()), top4);
      const __m128i ci = _mm_cvttps_epi32(g);
      const std::uint64_t c = pack_cell(static_cast<std::uint32_t>(_mm_cvtsi128_si32(ci)),
                                        static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_shuffle_epi32(ci, 0x55))),
                                        static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_shuffle_epi32(ci, 0xAA))));
      const bool fin = (_mm_movemask_ps(_mm_cmpeq_ps(_mm_sub_ps(v, v), _mm_setzero_ps())) & 7) == 7;
#else
      const std::uint64_t c = pack_cell(cell(q[0], o0), cell(q[1], o1), cell(q[2], o2));
      const bool fin = all_finite(q);
#endif
      const std::uint64_t k = s < slot_limit && fin ? c : kNoKey;
      key[w0 + j] = k;
      // A point not indexed has key kNoKey, which no indexed point has: one that follows it starts.
      const std::uint64_t continues = k != kNoKey && k == prev_key && s == prev_slot;
      const std::uint64_t starts_here = k != kNoKey && !continues;
      starts |= starts_here << j, conts |= continues << j;
      prev_key = k, prev_slot = s;
    }
    start[w0 / 64] = starts, cont[w0 / 64] = conts;
  }
}

void keys(const float* p, const std::uint8_t* slot, int slot_limit, std::size_t n, const float* origin_m, float inv_cell, std::uint64_t* key,
          std::uint64_t* start, std::uint64_t* cont) {
  const unsigned limit = static_cast<unsigned>(slot_limit);
  if (slot) keys_of<true>(p, slot, limit, n, origin_m, inv_cell, key, start, cont);
  else keys_of<false>(p, slot, limit, n, origin_m, inv_cell, key, start, cont);
}

void scatter(const float* p, std::size_t, const RunSegment* segment, std::size_t segments, std::uint32_t* fill, float* const xyz[3],
             std::uint32_t* index) {
  for (const RunSegment* g = segment; g != segment + segments; ++g) {
    const std::uint32_t at = fill[g->run];
    fill[g->run] += g->size;
    const float* q = p + 3 * static_cast<std::size_t>(g->begin);
    float *x = xyz[0] + at, *y = xyz[1] + at, *z = xyz[2] + at;
    std::uint32_t* idx = index + at;
    for (std::uint32_t k = 0; k < g->size; ++k, q += 3) x[k] = q[0], y[k] = q[1], z[k] = q[2], idx[k] = g->begin + k;
  }
}

void boxes(const float* const xyz[3], const std::uint32_t* run_begin, const std::uint32_t* group_begin, std::size_t runs,
           float* const group_lo[3], float* const group_hi[3], float* run_box) {
  for (std::size_t r = 0; r < runs; ++r) {
    const std::uint32_t b = run_begin[r], e = run_begin[r + 1];
    if (b == e) continue;
    float* lo = run_box + 6 * r;
    float* hi = lo + 3;
    for (int k = 0; k < 3; ++k) lo[k] = std::numeric_limits<float>::max(), hi[k] = -std::numeric_limits<float>::max();
    std::uint32_t g = group_begin[r];
    for (std::uint32_t j0 = b; j0 < e; j0 += kBoxGroup, ++g) {
      const std::uint32_t j1 = std::min(e, j0 + kBoxGroup);
      for (int k = 0; k < 3; ++k) {
        float glo = std::numeric_limits<float>::max(), ghi = -glo;
        for (std::uint32_t j = j0; j < j1; ++j) glo = std::min(glo, xyz[k][j]), ghi = std::max(ghi, xyz[k][j]);
        group_lo[k][g] = glo, group_hi[k][g] = ghi;
        lo[k] = std::min(lo[k], glo), hi[k] = std::max(hi[k], ghi);
      }
    }
  }
}

}  // namespace

IndexPassFns index_pass_baseline() { return {&bounds, &keys, &scatter, &boxes}; }

}  // namespace pcavr::cloud::detail
