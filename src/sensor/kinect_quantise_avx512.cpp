// The Kinect noise model's disparity quantiser in AVX-512 lanes (kinect_quantise.hpp). Built with
// -mavx512f and -ffp-contract=off (CMake): GCC would otherwise fuse the products and sums into
// FMAs, which round once instead of twice and so change the bits.
#include "sensor/kinect_quantise.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>

namespace pcavr::sensor::detail {
namespace {

// The SSE2 loop below in eight AVX-512 lanes, the same operations lane by lane (IEEE division,
// square root, products and sums are exact per lane; no fused multiply-add is written). Returns
// how many readings it did (a multiple of 8; the rest are left to the SSE2 loop).
std::size_t quantise(const QuantiseParams& s, const float* z, const float* g, float* out, std::size_t n) {
  const double bf = s.baseline_m * s.focal_px, step_den = s.baseline_m * s.focal_px * s.subpixel, num = bf * s.subpixel;
  const __m512d z0 = _mm512_set1_pd(s.sigma_z0_m), a = _mm512_set1_pd(s.sigma_a_m), b = _mm512_set1_pd(s.sigma_b_per_m);
  const __m512d den = _mm512_set1_pd(step_den), twelve = _mm512_set1_pd(12.0), zero = _mm512_setzero_pd();
  const __m512d vbf = _mm512_set1_pd(bf), sub = _mm512_set1_pd(s.subpixel), vnum = _mm512_set1_pd(num);
  const __m512d half = _mm512_set1_pd(0.5), mhalf = _mm512_set1_pd(-0.5), unit = _mm512_set1_pd(1.0);
  const __m512d limit = _mm512_set1_pd(2147483647.0);
  const __m512i sign = _mm512_set1_epi64(static_cast<long long>(0x8000000000000000ull));
  std::size_t k = 0;
  for (; k + 8 <= n; k += 8) {
    const __m512d zk = _mm512_cvtps_pd(_mm256_loadu_ps(z + k)), gk = _mm512_cvtps_pd(_mm256_loadu_ps(g + k));
    const __m512d dz = _mm512_sub_pd(zk, z0);
    const __m512d sz = _mm512_add_pd(a, _mm512_mul_pd(_mm512_mul_pd(b, dz), dz));
    const __m512d step = _mm512_div_pd(_mm512_mul_pd(zk, zk), den);
    const __m512d var = _mm512_sub_pd(_mm512_mul_pd(sz, sz), _mm512_div_pd(_mm512_mul_pd(step, step), twelve));
    const __m512d zn = _mm512_add_pd(zk, _mm512_mul_pd(_mm512_sqrt_pd(_mm512_max_pd(zero, var)), gk));
    const __m512d x = _mm512_mul_pd(_mm512_div_pd(vbf, zn), sub);
    const __m512i xi = _mm512_castpd_si512(x);
    const __m512d ax = _mm512_castsi512_pd(_mm512_andnot_si512(sign, xi));
    if (_mm512_cmp_pd_mask(ax, limit, _CMP_LT_OS) != 0xFF) {  // outside int32 (or NaN): scalar
      for (int l = 0; l < 8; ++l) out[k + l] = detail::quantised_noisy_depth(s, z[k + l], g[k + l]);
      continue;
    }
    const __m512d t = _mm512_cvtepi32_pd(_mm512_cvttpd_epi32(x)), f = _mm512_sub_pd(x, t);
    const __m512d up = _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(f, half, _CMP_GE_OS), unit);
    const __m512d down = _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(f, mhalf, _CMP_LE_OS), unit);
    const __m512i r = _mm512_castpd_si512(_mm512_add_pd(t, _mm512_sub_pd(up, down)));
    const __m512d dq = _mm512_castsi512_pd(_mm512_or_si512(_mm512_andnot_si512(sign, r), _mm512_and_si512(sign, xi)));
    const __m512d q = _mm512_maskz_div_pd(_mm512_cmp_pd_mask(dq, zero, _CMP_GT_OS), vnum, dq);  // dq > 0 ? num / dq : 0
    _mm256_storeu_ps(out + k, _mm512_cvtpd_ps(q));
  }
  return k;
}

}  // namespace

QuantiseFn quantised_noisy_depths_avx512() { return &quantise; }

}  // namespace pcavr::sensor::detail
#else
namespace pcavr::sensor::detail {
QuantiseFn quantised_noisy_depths_avx512() { return nullptr; }
}  // namespace pcavr::sensor::detail
#endif
