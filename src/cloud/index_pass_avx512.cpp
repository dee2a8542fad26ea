// The voxel index's per-point passes, 16 points a step in AVX-512 (CMake adds the flag on
// x86-64); see index_pass.hpp. The points' x, y, z are gathered from three registers of
// interleaved floats into one register each, so every lane does what the baseline does for
// one point.
#include "cloud/index_pass.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>

#include <algorithm>
#include <cfloat>
#include <cstring>


namespace pcavr::cloud::detail {
namespace {

// 16 points: the coordinates (lanes past the end of the cloud are masked off), which lanes hold
// finite points, and their slots (0 without slots).
struct Lanes {
  __m512 x, y, z;
  __mmask16 finite;
  __m512i slot;
};

// m: the lanes in use; readable: 16 points may be read from p (the lanes past m are ignored).
[[gnu::always_inline]] inline Lanes load(const float* p, const std::uint8_t* slot, std::size_t m, bool readable) {
  // Interleaved floats 0-15, 16-31, 32-47 of the 16 points.
  __m512 a, b, c;
  if (readable) {
    a = _mm512_loadu_ps(p), b = _mm512_loadu_ps(p + 16), c = _mm512_loadu_ps(p + 32);
  } else {
    const std::size_t f = 3 * m;
    const auto part = [&](std::size_t from) {
      const std::size_t k = f > from ? std::min<std::size_t>(16, f - from) : 0;
      return _mm512_maskz_loadu_ps(static_cast<__mmask16>((1u << k) - 1u), p + from);
    };
    a = part(0), b = part(16), c = part(32);
  }
  // x is float 3i, y 3i + 1, z 3i + 2: lanes 0-10 come from a and b, the rest from c.
  const __m512i ix0 = _mm512_setr_epi32(0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 30, 0, 0, 0, 0, 0);
  const __m512i ix1 = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 17, 20, 23, 26, 29);
  const __m512i iy0 = _mm512_setr_epi32(1, 4, 7, 10, 13, 16, 19, 22, 25, 28, 31, 0, 0, 0, 0, 0);
  const __m512i iy1 = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 18, 21, 24, 27, 30);
  const __m512i iz0 = _mm512_setr_epi32(2, 5, 8, 11, 14, 17, 20, 23, 26, 29, 0, 0, 0, 0, 0, 0);
  const __m512i iz1 = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 16, 19, 22, 25, 28, 31);
  Lanes l;
  l.x = _mm512_permutex2var_ps(_mm512_permutex2var_ps(a, ix0, b), ix1, c);
  l.y = _mm512_permutex2var_ps(_mm512_permutex2var_ps(a, iy0, b), iy1, c);
  l.z = _mm512_permutex2var_ps(_mm512_permutex2var_ps(a, iz0, b), iz1, c);
  // x - x is 0 for a finite x and NaN otherwise; the sum of the three is 0 only if all are finite.
  const __m512 d = _mm512_add_ps(_mm512_add_ps(_mm512_sub_ps(l.x, l.x), _mm512_sub_ps(l.y, l.y)), _mm512_sub_ps(l.z, l.z));
  const __mmask16 in = static_cast<__mmask16>(m == 16 ? 0xFFFFu : (1u << m) - 1u);
  l.finite = _mm512_mask_cmp_ps_mask(in, d, _mm512_setzero_ps(), _CMP_EQ_OQ);
  if (!slot) {
    l.slot = _mm512_setzero_si512();
  } else if (readable) {
    l.slot = _mm512_cvtepu8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(slot)));
  } else {
    alignas(16) std::uint8_t s[16] = {};
    std::memcpy(s, slot, m);
    l.slot = _mm512_cvtepu8_epi32(_mm_load_si128(reinterpret_cast<const __m128i*>(s)));
  }
  return l;
}

float reduce_min(__m512 v) { return _mm512_reduce_min_ps(v); }
float reduce_max(__m512 v) { return _mm512_reduce_max_ps(v); }

void bounds(const float* p, const std::uint8_t* slot, int slot_limit, std::size_t n, CloudBounds& b) {
  __m512 lo[3], hi[3];
  for (int k = 0; k < 3; ++k) lo[k] = _mm512_set1_ps(FLT_MAX), hi[k] = _mm512_set1_ps(-FLT_MAX);
  __m512i max_slot = _mm512_setzero_si512();
  const __m512i slots = _mm512_set1_epi32(slot_limit);
  std::size_t finite = 0;
  for (std::size_t i = 0; i < n; i += 16) {
    const std::size_t m = std::min<std::size_t>(16, n - i);
    const Lanes l = load(p + 3 * i, slot ? slot + i : nullptr, m, m == 16);
    const __m512 c[3] = {l.x, l.y, l.z};
    for (int k = 0; k < 3; ++k) {
      lo[k] = _mm512_mask_min_ps(lo[k], l.finite, lo[k], c[k]);
      hi[k] = _mm512_mask_max_ps(hi[k], l.finite, hi[k], c[k]);
    }
    finite += static_cast<std::size_t>(__builtin_popcount(l.finite));
    const __mmask16 counted = _mm512_mask_cmplt_epi32_mask(l.finite, l.slot, slots);
    max_slot = _mm512_mask_max_epi32(max_slot, counted, max_slot, l.slot);
  }
  for (int k = 0; k < 3; ++k) b.lo[k] = reduce_min(lo[k]), b.hi[k] = reduce_max(hi[k]);
  b.finite = finite;
  b.max_slot = _mm512_reduce_max_epi32(max_slot);
}

void keys(const float* p, const std::uint8_t* slot, int slot_limit, std::size_t n, const float* origin_m, float inv_cell, std::uint64_t* key,
          std::uint64_t* start, std::uint64_t* cont) {
  const __m512 o[3] = {_mm512_set1_ps(origin_m[0]), _mm512_set1_ps(origin_m[1]), _mm512_set1_ps(origin_m[2])};
  const __m512 inv = _mm512_set1_ps(inv_cell), zero = _mm512_setzero_ps();
  const __m512 top = _mm512_set1_ps(static_cast<float>(kMaxCellCoord));
  const __m512i slots = _mm512_set1_epi32(slot_limit), none = _mm512_set1_epi64(static_cast<long long>(kNoKey));
  std::fill(start, start + (n + 63) / 64, 0);
  std::fill(cont, cont + (n + 63) / 64, 0);
  // The previous 16 points' keys (two registers of 8) and slots: kNoKey before the first.
  __m512i prev_key = none, prev_slot = _mm512_setzero_si512();
  for (std::size_t i = 0; i < n; i += 16) {
    const std::size_t m = std::min<std::size_t>(16, n - i);
    const Lanes l = load(p + 3 * i, slot ? slot + i : nullptr, m, m == 16);
    const __mmask16 indexed = _mm512_mask_cmplt_epi32_mask(l.finite, l.slot, slots);
    const __m512 c[3] = {l.x, l.y, l.z};
    __m512i cell[3];
    for (int k = 0; k < 3; ++k) {
      // The baseline's min(max(g, 0), top): on finite lanes the order of the operands is moot.
      const __m512 g = _mm512_min_ps(_mm512_max_ps(_mm512_mul_ps(_mm512_sub_ps(c[k], o[k]), inv), zero), top);
      cell[k] = _mm512_cvttps_epi32(g);
    }
    std::uint64_t out[16];
    __mmask8 same_key[2];
    for (int h = 0; h < 2; ++h) {
      const auto wide = [&](int k) {
        return _mm512_cvtepu32_epi64(h ? _mm512_extracti64x4_epi64(cell[k], 1) : _mm512_castsi512_si256(cell[k]));
      };
      const __m512i kx = _mm512_slli_epi64(wide(0), 2 * kKeyBits), ky = _mm512_slli_epi64(wide(1), kKeyBits);
      const __m512i kk = _mm512_or_si512(_mm512_or_si512(kx, ky), wide(2));
      const __mmask8 half = static_cast<__mmask8>(h ? indexed >> 8 : indexed & 0xFF);
      const __m512i k = _mm512_mask_blend_epi64(half, none, kk);
      _mm512_storeu_si512(out + 8 * h, k);
      // Each lane against the lane before it (the last of the previous register for lane 0).
      same_key[h] = _mm512_cmpeq_epi64_mask(k, _mm512_alignr_epi64(k, prev_key, 7));
      prev_key = k;
    }
    const __mmask16 same_slot = _mm512_cmpeq_epi32_mask(l.slot, _mm512_alignr_epi32(l.slot, prev_slot, 15));
    prev_slot = l.slot;
    // A point not indexed has key kNoKey, which no indexed point has: one that follows it starts.
    const unsigned continues = indexed & same_slot & (static_cast<unsigned>(same_key[0]) | static_cast<unsigned>(same_key[1]) << 8);
    const unsigned starts = indexed & ~continues;
    start[i / 64] |= static_cast<std::uint64_t>(starts) << (i % 64);
    cont[i / 64] |= static_cast<std::uint64_t>(continues) << (i % 64);
    std::memcpy(key + i, out, m * sizeof(std::uint64_t));
  }
}

void scatter(const float* p, std::size_t n, const RunSegment* segment, std::size_t segments, std::uint32_t* fill, float* const xyz[3],
             std::uint32_t* index) {
  const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  for (const RunSegment* g = segment; g != segment + segments; ++g) {
    const std::uint32_t at = fill[g->run];
    fill[g->run] += g->size;
    for (std::uint32_t k = 0; k < g->size; k += 16) {
      const std::uint32_t m = std::min<std::uint32_t>(16, g->size - k), i = g->begin + k;
      const Lanes l = load(p + 3 * static_cast<std::size_t>(i), nullptr, m, i + 16 <= n);
      const __mmask16 in = static_cast<__mmask16>((1u << m) - 1u);
      _mm512_mask_storeu_ps(xyz[0] + at + k, in, l.x);
      _mm512_mask_storeu_ps(xyz[1] + at + k, in, l.y);
      _mm512_mask_storeu_ps(xyz[2] + at + k, in, l.z);
      _mm512_mask_storeu_epi32(index + at + k, in, _mm512_add_epi32(lane, _mm512_set1_epi32(static_cast<int>(i))));
    }
  }
}

// One group is one register per axis (a short group's missing lanes masked off).
void boxes(const float* const xyz[3], const std::uint32_t* run_begin, const std::uint32_t* group_begin, std::size_t runs,
           float* const group_lo[3], float* const group_hi[3], float* run_box) {
  static_assert(kBoxGroup == 16, "one group per 16-lane register");
  for (std::size_t r = 0; r < runs; ++r) {
    const std::uint32_t b = run_begin[r], e = run_begin[r + 1];
    if (b == e) continue;
    __m512 lo[3], hi[3];
    for (int k = 0; k < 3; ++k) lo[k] = _mm512_set1_ps(FLT_MAX), hi[k] = _mm512_set1_ps(-FLT_MAX);
    std::uint32_t g = group_begin[r];
    for (std::uint32_t j = b; j < e; j += 16, ++g) {
      const std::uint32_t m = std::min<std::uint32_t>(16, e - j);
      const __mmask16 in = static_cast<__mmask16>((1u << m) - 1u);
      for (int k = 0; k < 3; ++k) {
        const __m512 v = _mm512_maskz_loadu_ps(in, xyz[k] + j);
        group_lo[k][g] = _mm512_mask_reduce_min_ps(in, v);
        group_hi[k][g] = _mm512_mask_reduce_max_ps(in, v);
        lo[k] = _mm512_mask_min_ps(lo[k], in, lo[k], v);
        hi[k] = _mm512_mask_max_ps(hi[k], in, hi[k], v);
      }
    }
    for (int k = 0; k < 3; ++k) run_box[6 * r + k] = reduce_min(lo[k]), run_box[6 * r + 3 + k] = reduce_max(hi[k]);
  }
}

}  // namespace

IndexPassFns index_pass_avx512() { return {&bounds, &keys, &scatter, &boxes}; }

}  // namespace pcavr::cloud::detail
#else
namespace pcavr::cloud::detail {
IndexPassFns index_pass_avx512() { return {nullptr, nullptr, nullptr, nullptr}; }
}  // namespace pcavr::cloud::detail
#endif
