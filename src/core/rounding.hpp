#pragma once
// Rounding without a libm call. The portable x86-64 build (SSE2) has no roundsd, so std::round,
// std::lround and std::nearbyint are calls, several per pixel of a camera frame (Kinect noise,
// depth in mm). Each function returns exactly what its std:: counterpart does, for every input
// (tests/core/test_rounding.cpp); inputs outside the fast path's range go to std::.
#include <cmath>
#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pcavr {

// std::round: halfway cases away from zero. Branch-free on the fast path: the fraction is as
// likely above as below a half, so a branch on it is mispredicted half the time.
inline double round_half_away(double x) {
  if (!(std::abs(x) < 4503599627370496.0)) return std::round(x);  // >= 2^52: an integer already; NaN, inf
  const double t = static_cast<double>(static_cast<std::int64_t>(x));  // toward zero, exact below 2^52
#if defined(__SSE2__)
  const __m128d f = _mm_set_sd(x - t);  // exact
  const __m128d one = _mm_set_sd(1.0);
  const __m128d up = _mm_and_pd(_mm_cmpge_sd(f, _mm_set_sd(0.5)), one);
  const __m128d down = _mm_and_pd(_mm_cmple_sd(f, _mm_set_sd(-0.5)), one);
  return std::copysign(t + _mm_cvtsd_f64(_mm_sub_sd(up, down)), x);  // std::round(-0.3) is -0.0
#else
  const double f = x - t;
  return std::copysign(t + (f >= 0.5 ? 1.0 : 0.0) - (f <= -0.5 ? 1.0 : 0.0), x);
#endif
}

// std::lround for results that fit a long.
inline long lround_half_away(double x) {
  if (!(std::abs(x) < 4503599627370496.0)) return std::lround(x);
  return static_cast<long>(round_half_away(x));
}

// static_cast<int>(std::nearbyint(x)): to nearest in the current rounding mode (ties to even).
inline int nearbyint_to_int(float x) {
#if defined(__SSE2__)
  if (std::abs(x) < 2147483520.0f) return _mm_cvtss_si32(_mm_set_ss(x));  // cvtss2si rounds by MXCSR, as nearbyint
#endif
  return static_cast<int>(std::nearbyint(x));
}

}  // namespace pcavr
