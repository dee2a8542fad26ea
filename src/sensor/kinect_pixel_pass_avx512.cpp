// The Kinect noise model's pixel pass in AVX-512 lanes (kinect_pixel_pass.hpp). Built with
// -mavx512f and -ffp-contract=off (CMake): no product and sum may fuse into an FMA, or the
// grazing test's normal would round differently from the scalar loop's.
#include "sensor/kinect_pixel_pass.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>

namespace pcavr::sensor::detail {
namespace {

// 0 < z < inf: a reading (NaN fails both).
__mmask16 reading(__m512 z) {
  return _mm512_cmp_ps_mask(z, _mm512_setzero_ps(), _CMP_GT_OQ) & _mm512_cmp_ps_mask(z, _mm512_set1_ps(__builtin_inff()), _CMP_LT_OQ);
}

// |x| by clearing the sign bit (an integer AND: _mm512_and_ps needs AVX512DQ).
__m512 abs_ps(__m512 x) { return _mm512_castsi512_ps(_mm512_and_si512(_mm512_castps_si512(x), _mm512_set1_epi32(0x7fffffff))); }

__m512 abs_diff(__m512 a, __m512 b) { return abs_ps(_mm512_sub_ps(a, b)); }

int pass(const PixelPassParams& p, int v, const PixelDraws& d, std::uint32_t* at, std::uint32_t* src, float* zr, float* gr,
         std::size_t& kept, PixelPassCounts& c) {
  const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512i zero_i = _mm512_setzero_si512(), w_last = _mm512_set1_epi32(p.W - 1), h_last = _mm512_set1_epi32(p.H - 1);
  const __m512i vW = _mm512_set1_epi32(p.W), vrow = _mm512_set1_epi32(v), one_i = _mm512_set1_epi32(1);
  const __m512 lat = _mm512_set1_ps(p.lat), zmin = _mm512_set1_ps(p.zmin), zmax = _mm512_set1_ps(p.zmax);
  const __m512 edge = _mm512_set1_ps(p.edge), cos2 = _mm512_set1_ps(p.cos2_grazing), one = _mm512_set1_ps(1.0f);
  const __m512 zero = _mm512_setzero_ps(), int_limit = _mm512_set1_ps(2147483520.0f);
  const __m512i drop_below = _mm512_set1_epi32(static_cast<int>(p.dropout_below));
  const std::size_t row0 = static_cast<std::size_t>(v) * static_cast<std::size_t>(p.W);
  int u = 0;
  for (; u + 16 <= p.W; u += 16) {
    const __m512 n0 = _mm512_loadu_ps(d.n0 + u), n1 = _mm512_loadu_ps(d.n1 + u);
    const __m512 j0 = _mm512_mul_ps(lat, n0), j1 = _mm512_mul_ps(lat, n1);
    if (_mm512_cmp_ps_mask(abs_ps(j0), int_limit, _CMP_LT_OQ) != 0xFFFF || _mm512_cmp_ps_mask(abs_ps(j1), int_limit, _CMP_LT_OQ) != 0xFFFF)
      break;  // a jitter outside int: the scalar loop takes the row from here
    const __m512 zc = _mm512_loadu_ps(p.clean + row0 + static_cast<std::size_t>(u));
    const __mmask16 clean_ok = reading(zc);
    c.valid_in += static_cast<std::size_t>(__builtin_popcount(clean_ok));
    // The jittered source pixel (cvtps2dq rounds by MXCSR, as nearbyint_to_int), clamped.
    const __m512i ui = _mm512_add_epi32(_mm512_set1_epi32(u), lane);
    const __m512i us = _mm512_min_epi32(_mm512_max_epi32(_mm512_add_epi32(ui, _mm512_cvtps_epi32(j0)), zero_i), w_last);
    const __m512i vs = _mm512_min_epi32(_mm512_max_epi32(_mm512_add_epi32(vrow, _mm512_cvtps_epi32(j1)), zero_i), h_last);
    const __m512i si = _mm512_add_epi32(_mm512_mullo_epi32(vs, vW), us);
    const __m512 z = _mm512_mask_i32gather_ps(zero, clean_ok, si, p.clean, 4);
    const __mmask16 has = clean_ok & reading(z);
    const __mmask16 in_range = has & _mm512_cmp_ps_mask(z, zmin, _CMP_GE_OQ) & _mm512_cmp_ps_mask(z, zmax, _CMP_LE_OQ);
    c.out_of_range += static_cast<std::size_t>(__builtin_popcount(has & ~in_range));
    // Interior source pixels: the edge and grazing tests from its four neighbours.
    const __mmask16 interior = in_range & _mm512_cmp_epi32_mask(us, zero_i, _MM_CMPINT_GT) &
                               _mm512_cmp_epi32_mask(us, w_last, _MM_CMPINT_LT) & _mm512_cmp_epi32_mask(vs, zero_i, _MM_CMPINT_GT) &
                               _mm512_cmp_epi32_mask(vs, h_last, _MM_CMPINT_LT);
    const __m512 zl = _mm512_mask_i32gather_ps(zero, interior, _mm512_sub_epi32(si, one_i), p.clean, 4);
    const __m512 zrt = _mm512_mask_i32gather_ps(zero, interior, _mm512_add_epi32(si, one_i), p.clean, 4);
    const __m512 zu = _mm512_mask_i32gather_ps(zero, interior, _mm512_sub_epi32(si, vW), p.clean, 4);
    const __m512 zd = _mm512_mask_i32gather_ps(zero, interior, _mm512_add_epi32(si, vW), p.clean, 4);
    const __mmask16 is_edge = interior & (_mm512_cmp_ps_mask(abs_diff(zl, z), edge, _CMP_GT_OQ) |
                                          _mm512_cmp_ps_mask(abs_diff(zrt, z), edge, _CMP_GT_OQ) |
                                          _mm512_cmp_ps_mask(abs_diff(zu, z), edge, _CMP_GT_OQ) |
                                          _mm512_cmp_ps_mask(abs_diff(zd, z), edge, _CMP_GT_OQ));
    const __m512i k = _mm512_loadu_si512(d.k + u);
    const __mmask16 edge_drop = is_edge & _mm512_cmp_epu32_mask(k, drop_below, _MM_CMPINT_LT);
    c.edge_dropouts += static_cast<std::size_t>(__builtin_popcount(edge_drop));
    const __mmask16 flat = interior & ~is_edge;
    const __m512 a0 = _mm512_mask_i32gather_ps(zero, flat, us, p.ax, 4), b0 = _mm512_mask_i32gather_ps(zero, flat, vs, p.by, 4);
    const __m512 a_r = _mm512_mask_i32gather_ps(zero, flat, _mm512_add_epi32(us, one_i), p.ax, 4);
    const __m512 a_l = _mm512_mask_i32gather_ps(zero, flat, _mm512_sub_epi32(us, one_i), p.ax, 4);
    const __m512 b_d = _mm512_mask_i32gather_ps(zero, flat, _mm512_add_epi32(vs, one_i), p.by, 4);
    const __m512 b_u = _mm512_mask_i32gather_ps(zero, flat, _mm512_sub_epi32(vs, one_i), p.by, 4);
    const __m512 dxx = _mm512_sub_ps(_mm512_mul_ps(a_r, zrt), _mm512_mul_ps(a_l, zl));
    const __m512 dxz = _mm512_sub_ps(zrt, zl), dxy = _mm512_mul_ps(b0, dxz);
    const __m512 dyz = _mm512_sub_ps(zd, zu), dyx = _mm512_mul_ps(a0, dyz);
    const __m512 dyy = _mm512_sub_ps(_mm512_mul_ps(b_d, zd), _mm512_mul_ps(b_u, zu));
    const __m512 nx = _mm512_sub_ps(_mm512_mul_ps(dxy, dyz), _mm512_mul_ps(dxz, dyy));
    const __m512 ny = _mm512_sub_ps(_mm512_mul_ps(dxz, dyx), _mm512_mul_ps(dxx, dyz));
    const __m512 nz = _mm512_sub_ps(_mm512_mul_ps(dxx, dyy), _mm512_mul_ps(dxy, dyx));
    const __m512 dot = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(nx, a0), _mm512_mul_ps(ny, b0)), nz);
    const __m512 nn2 = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(nx, nx), _mm512_mul_ps(ny, ny)), _mm512_mul_ps(nz, nz));
    const __m512 rr2 = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(a0, a0), _mm512_mul_ps(b0, b0)), one);
    const __mmask16 grazing = flat & _mm512_cmp_ps_mask(nn2, zero, _CMP_GT_OQ) &
                              _mm512_cmp_ps_mask(_mm512_mul_ps(dot, dot), _mm512_mul_ps(_mm512_mul_ps(cos2, nn2), rr2), _CMP_LT_OQ);
    c.grazing_dropouts += static_cast<std::size_t>(__builtin_popcount(grazing));
    const __mmask16 keep = in_range & ~edge_drop & ~grazing;
    _mm512_mask_compressstoreu_epi32(at + kept, keep, _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(row0)), ui));
    _mm512_mask_compressstoreu_epi32(src + kept, keep, si);
    _mm512_mask_compressstoreu_ps(zr + kept, keep, z);
    _mm512_mask_compressstoreu_ps(gr + kept, keep, _mm512_loadu_ps(d.n2 + u));
    kept += static_cast<std::size_t>(__builtin_popcount(keep));
  }
  return u;
}

}  // namespace

PixelPassFn pixel_pass_avx512() { return &pass; }

}  // namespace pcavr::sensor::detail
#else
namespace pcavr::sensor::detail {
PixelPassFn pixel_pass_avx512() { return nullptr; }
}  // namespace pcavr::sensor::detail
#endif
