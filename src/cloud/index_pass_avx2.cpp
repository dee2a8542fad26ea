// The voxel index's per-point passes, 8 points a step in AVX2 (CMake adds the flag on x86-64);
// see index_pass.hpp. As in the AVX-512 build, the points' x, y, z are gathered from three
// registers of interleaved floats into one register each (here by blends and a permute).
#include "cloud/index_pass.hpp"

#if defined(__AVX2__)
#include <immintrin.h>

#include <algorithm>
#include <cfloat>
#include <cstring>

namespace pcavr::cloud::detail {
namespace {

// 8 points: the coordinates (lanes past the end of the cloud are zero), the lanes that hold
// finite points (all ones), and their slots (0 without slots).
struct Lanes {
  __m256 x, y, z;
  __m256 finite;
  __m256i slot;
};

// All ones in lanes [0, m).
inline __m256i first_lanes(std::size_t m) {
  return _mm256_cmpgt_epi32(_mm256_set1_epi32(static_cast<int>(m)), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
}

// m: the lanes in use; readable: 8 points may be read from p (the lanes past m are ignored).
[[gnu::always_inline]] inline Lanes load(const float* p, const std::uint8_t* slot, std::size_t m, bool readable) {
  // Interleaved floats 0-7, 8-15, 16-23 of the 8 points.
  __m256 a, b, c;
  if (readable) {
    a = _mm256_loadu_ps(p), b = _mm256_loadu_ps(p + 8), c = _mm256_loadu_ps(p + 16);
  } else {
    const std::size_t f = 3 * m;
    const auto part = [&](std::size_t from) {
      return f > from ? _mm256_maskload_ps(p + from, first_lanes(std::min<std::size_t>(8, f - from))) : _mm256_setzero_ps();
    };
    a = part(0), b = part(8), c = part(16);
  }
  // x is float 3i: a0 a3 a6 b1 b4 b7 c2 c5, blended into one register and put in order.
  Lanes l;
  l.x = _mm256_permutevar8x32_ps(_mm256_blend_ps(_mm256_blend_ps(a, b, 0x92), c, 0x24), _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5));
  l.y = _mm256_permutevar8x32_ps(_mm256_blend_ps(_mm256_blend_ps(a, b, 0x24), c, 0x49), _mm256_setr_epi32(1, 4, 7, 2, 5, 0, 3, 6));
  l.z = _mm256_permutevar8x32_ps(_mm256_blend_ps(_mm256_blend_ps(a, b, 0x49), c, 0x92), _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7));
  // x - x is 0 for a finite x and NaN otherwise; the sum of the three is 0 only if all are finite.
  const __m256 d = _mm256_add_ps(_mm256_add_ps(_mm256_sub_ps(l.x, l.x), _mm256_sub_ps(l.y, l.y)), _mm256_sub_ps(l.z, l.z));
  l.finite = _mm256_and_ps(_mm256_cmp_ps(d, _mm256_setzero_ps(), _CMP_EQ_OQ), _mm256_castsi256_ps(first_lanes(m)));
  if (!slot) {
    l.slot = _mm256_setzero_si256();
  } else if (readable) {
    l.slot = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(slot)));
  } else {
    std::uint8_t s[8] = {};
    std::memcpy(s, slot, m);
    l.slot = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(s)));
  }
  return l;
}

float hmin(__m256 v) {
  v = _mm256_min_ps(v, _mm256_permute2f128_ps(v, v, 1));
  v = _mm256_min_ps(v, _mm256_shuffle_ps(v, v, 0x4E));
  return _mm256_cvtss_f32(_mm256_min_ps(v, _mm256_shuffle_ps(v, v, 0xB1)));
}
float hmax(__m256 v) {
  v = _mm256_max_ps(v, _mm256_permute2f128_ps(v, v, 1));
  v = _mm256_max_ps(v, _mm256_shuffle_ps(v, v, 0x4E));
  return _mm256_cvtss_f32(_mm256_max_ps(v, _mm256_shuffle_ps(v, v, 0xB1)));
}

void bounds(const float* p, const std::uint8_t* slot, int slot_limit, std::size_t n, CloudBounds& b) {
  const __m256 big = _mm256_set1_ps(FLT_MAX), small = _mm256_set1_ps(-FLT_MAX);
  __m256 lo[3] = {big, big, big}, hi[3] = {small, small, small};
  __m256i max_slot = _mm256_setzero_si256();
  const __m256i slots = _mm256_set1_epi32(slot_limit);
  std::size_t finite = 0;
  for (std::size_t i = 0; i < n; i += 8) {
    const std::size_t m = std::min<std::size_t>(8, n - i);
    const Lanes l = load(p + 3 * i, slot ? slot + i : nullptr, m, m == 8);
    const __m256 c[3] = {l.x, l.y, l.z};
    for (int k = 0; k < 3; ++k) {
      lo[k] = _mm256_min_ps(lo[k], _mm256_blendv_ps(big, c[k], l.finite));
      hi[k] = _mm256_max_ps(hi[k], _mm256_blendv_ps(small, c[k], l.finite));
    }
    finite += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(_mm256_movemask_ps(l.finite))));
    // Slots are >= 0, so a lane not counted is 0 and leaves the maximum as it is.
    const __m256i counted = _mm256_and_si256(_mm256_castps_si256(l.finite), _mm256_cmpgt_epi32(slots, l.slot));
    max_slot = _mm256_max_epi32(max_slot, _mm256_and_si256(l.slot, counted));
  }
  for (int k = 0; k < 3; ++k) b.lo[k] = hmin(lo[k]), b.hi[k] = hmax(hi[k]);
  b.finite = finite;
  alignas(32) std::int32_t s[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(s), max_slot);
  b.max_slot = *std::max_element(s, s + 8);
}

void keys(const float* p, const std::uint8_t* slot, int slot_limit, std::size_t n, const float* origin_m, float inv_cell, std::uint64_t* key,
          std::uint64_t* start, std::uint64_t* cont) {
  const __m256 o[3] = {_mm256_set1_ps(origin_m[0]), _mm256_set1_ps(origin_m[1]), _mm256_set1_ps(origin_m[2])};
  const __m256 inv = _mm256_set1_ps(inv_cell), zero = _mm256_setzero_ps();
  const __m256 top = _mm256_set1_ps(static_cast<float>(kMaxCellCoord));
  const __m256i slots = _mm256_set1_epi32(slot_limit), none = _mm256_set1_epi64x(static_cast<long long>(kNoKey));
  std::fill(start, start + (n + 63) / 64, 0);
  std::fill(cont, cont + (n + 63) / 64, 0);
  // The previous 4 points' keys and 8 points' slots: kNoKey before the first.
  __m256i prev_key = none, prev_slot = _mm256_setzero_si256();
  for (std::size_t i = 0; i < n; i += 8) {
    const std::size_t m = std::min<std::size_t>(8, n - i);
    const Lanes l = load(p + 3 * i, slot ? slot + i : nullptr, m, m == 8);
    const __m256i indexed = _mm256_and_si256(_mm256_castps_si256(l.finite), _mm256_cmpgt_epi32(slots, l.slot));
    const __m256 c[3] = {l.x, l.y, l.z};
    __m256i cell[3];
    for (int k = 0; k < 3; ++k) {
      // The baseline's min(max(g, 0), top): on finite lanes the order of the operands is moot.
      cell[k] = _mm256_cvttps_epi32(_mm256_min_ps(_mm256_max_ps(_mm256_mul_ps(_mm256_sub_ps(c[k], o[k]), inv), zero), top));
    }
    std::uint64_t out[8];
    unsigned same_key = 0;
    for (int h = 0; h < 2; ++h) {
      const auto wide = [&](__m256i v) { return _mm256_cvtepu32_epi64(h ? _mm256_extracti128_si256(v, 1) : _mm256_castsi256_si128(v)); };
      const __m256i kk = _mm256_or_si256(_mm256_or_si256(_mm256_slli_epi64(wide(cell[0]), 2 * kKeyBits), _mm256_slli_epi64(wide(cell[1]), kKeyBits)),
                                         wide(cell[2]));
      const __m256i in = _mm256_cvtepi32_epi64(h ? _mm256_extracti128_si256(indexed, 1) : _mm256_castsi256_si128(indexed));
      const __m256i k = _mm256_blendv_epi8(none, kk, in);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + 4 * h), k);
      // Each lane against the lane before it (the last of the previous register for lane 0).
      const __m256i before = _mm256_alignr_epi8(k, _mm256_permute2x128_si256(prev_key, k, 0x21), 8);
      same_key |= static_cast<unsigned>(_mm256_movemask_pd(_mm256_castsi256_pd(_mm256_cmpeq_epi64(k, before)))) << (4 * h);
      prev_key = k;
    }
    const __m256i slot_before = _mm256_alignr_epi8(l.slot, _mm256_permute2x128_si256(prev_slot, l.slot, 0x21), 12);
    const unsigned same_slot = static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(l.slot, slot_before))));
    prev_slot = l.slot;
    // A point not indexed has key kNoKey, which no indexed point has: one that follows it starts.
    const unsigned in = static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(indexed)));
    const unsigned continues = in & same_slot & same_key;
    start[i / 64] |= static_cast<std::uint64_t>(in & ~continues) << (i % 64);
    cont[i / 64] |= static_cast<std::uint64_t>(continues) << (i % 64);
    std::memcpy(key + i, out, m * sizeof(std::uint64_t));
  }
}

void scatter(const float* p, std::size_t n, const RunSegment* segment, std::size_t segments, std::uint32_t* fill, float* const xyz[3],
             std::uint32_t* index) {
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (const RunSegment* g = segment; g != segment + segments; ++g) {
    const std::uint32_t at = fill[g->run];
    fill[g->run] += g->size;
    for (std::uint32_t k = 0; k < g->size; k += 8) {
      const std::uint32_t m = std::min<std::uint32_t>(8, g->size - k), i = g->begin + k;
      const Lanes l = load(p + 3 * static_cast<std::size_t>(i), nullptr, m, i + 8 <= n);
      const __m256i in = first_lanes(m);
      _mm256_maskstore_ps(xyz[0] + at + k, in, l.x);
      _mm256_maskstore_ps(xyz[1] + at + k, in, l.y);
      _mm256_maskstore_ps(xyz[2] + at + k, in, l.z);
      _mm256_maskstore_epi32(reinterpret_cast<int*>(index + at + k), in, _mm256_add_epi32(lane, _mm256_set1_epi32(static_cast<int>(i))));
    }
  }
}

// A group is two registers per axis (a short group's missing lanes set to the neutral bound).
void boxes(const float* const xyz[3], const std::uint32_t* run_begin, const std::uint32_t* group_begin, std::size_t runs,
           float* const group_lo[3], float* const group_hi[3], float* run_box) {
  static_assert(kBoxGroup == 16, "one group per two 8-lane registers");
  const __m256 big = _mm256_set1_ps(FLT_MAX), small = _mm256_set1_ps(-FLT_MAX);
  for (std::size_t r = 0; r < runs; ++r) {
    const std::uint32_t b = run_begin[r], e = run_begin[r + 1];
    if (b == e) continue;
    float* lo = run_box + 6 * r;
    float* hi = lo + 3;
    for (int k = 0; k < 3; ++k) lo[k] = FLT_MAX, hi[k] = -FLT_MAX;
    std::uint32_t g = group_begin[r];
    for (std::uint32_t j = b; j < e; j += 16, ++g) {
      const std::uint32_t m = std::min<std::uint32_t>(16, e - j);
      const __m256i in0 = first_lanes(m), in1 = first_lanes(m > 8 ? m - 8 : 0);
      for (int k = 0; k < 3; ++k) {
        const __m256 v0 = _mm256_maskload_ps(xyz[k] + j, in0);
        const __m256 v1 = m > 8 ? _mm256_maskload_ps(xyz[k] + j + 8, in1) : _mm256_setzero_ps();
        const __m256 m0 = _mm256_castsi256_ps(in0), m1 = _mm256_castsi256_ps(in1);
        const float glo = hmin(_mm256_min_ps(_mm256_blendv_ps(big, v0, m0), _mm256_blendv_ps(big, v1, m1)));
        const float ghi = hmax(_mm256_max_ps(_mm256_blendv_ps(small, v0, m0), _mm256_blendv_ps(small, v1, m1)));
        group_lo[k][g] = glo, group_hi[k][g] = ghi;
        lo[k] = std::min(lo[k], glo), hi[k] = std::max(hi[k], ghi);
      }
    }
  }
}

}  // namespace

IndexPassFns index_pass_avx2() { return {&bounds, &keys, &scatter, &boxes}; }

}  // namespace pcavr::cloud::detail
#else
namespace pcavr::cloud::detail {
IndexPassFns index_pass_avx2() { return {nullptr, nullptr, nullptr, nullptr}; }
}  // namespace pcavr::cloud::detail
#endif
