// The 5x5x5 median's row kernel, included by each median_kernel_*.cpp inside its own namespace
// (PCAVR_KERNEL_NS) and compiled with that file's instruction set. No include guard: one
// inclusion per translation unit, by design.
//
// kW neighbouring pixels at once (SSE 4, AVX2 8, AVX-512 16): their 25 window depths, those
// outside the depth window replaced by -inf and +inf in equal numbers (one more +inf when that
// number is odd), so the valid depths' two middle ones always land at sorted positions 11 and 12;
// a compare-exchange network (Batcher's 32-sort, pruned to 25 inputs and to the two outputs)
// puts them there.
#include <cstdint>
#include <cstring>
#include <limits>

namespace pcavr::cloud::PCAVR_KERNEL_NS {

#include "core/simd_lanes_impl.hpp"

// Lane-wise min / max; no NaN reaches them.
[[gnu::always_inline]] inline V vmin(V a, V b) { return a < b ? a : b; }
[[gnu::always_inline]] inline V vmax(V a, V b) { return a < b ? b : a; }

// The network: Batcher's odd-even merge sort of 32, without the pairs that touch inputs 25..31
// (they would hold +inf and exchange nothing) and without the pairs outputs 11 and 12 do not
// depend on.
struct Network {
  std::uint8_t i[256] = {}, j[256] = {};
  int size = 0;
  constexpr Network() {
    std::uint8_t ai[256] = {}, aj[256] = {};
    int n = 0;
    for (int p = 1; p < 32; p <<= 1)
      for (int k = p; k >= 1; k >>= 1)
        for (int a = k % p; a + k < 32; a += 2 * k)
          for (int b = 0; b < k && a + b + k < 32; ++b)
            if ((a + b) / (2 * p) == (a + b + k) / (2 * p) && a + b + k < 25) {
              ai[n] = static_cast<std::uint8_t>(a + b);
              aj[n] = static_cast<std::uint8_t>(a + b + k);
              ++n;
            }
    bool need[32] = {};
    need[11] = need[12] = true;
    bool keep[256] = {};
    for (int e = n - 1; e >= 0; --e)
      if (need[ai[e]] || need[aj[e]]) keep[e] = need[ai[e]] = need[aj[e]] = true;
    for (int e = 0; e < n; ++e)
      if (keep[e]) i[size] = ai[e], j[size] = aj[e], ++size;
  }
};
constexpr Network kNetwork;

void median_row(const float* c, int P, int W, float half, float* median, std::int32_t* count) {
  const V inf = V{} + std::numeric_limits<float>::infinity(), h = V{} + half;
  for (int u = 0; u < W; u += kW) {
    const float* p = c + u;
    const V zc = load<V>(p);
    const M valid_centre = zc == zc;
    const int lanes = W - u < kW ? W - u : kW;
    bool any = false;
    for (int l = 0; l < kW; ++l) any |= valid_centre[l] != 0;
    if (!any) {  // no centre depth here (e.g. all beyond the pass-through box)
      for (int l = 0; l < lanes; ++l) median[u + l] = 0.0f, count[u + l] = 0;
      continue;
    }
    // Pass 1: how many window depths lie in the depth window.
    M n{};
    for (int dv = -2; dv <= 2; ++dv)
      for (int du = -2; du <= 2; ++du) {
        const V d = load<V>(p + dv * P + du) - zc;
        n -= (d <= h) & (d >= -h);  // NaN compares false: holes are skipped
      }
    // Pass 2: the depths, the others as -inf (the first (25 - n) / 2 of them) or +inf.
    const M neg_wanted = (25 - n) / 2;
    M neg{};
    V z[25];
    for (int dv = -2, k = 0; dv <= 2; ++dv)
      for (int du = -2; du <= 2; ++du, ++k) {
        const V v = load<V>(p + dv * P + du);
        const V d = v - zc;
        const M in = (d <= h) & (d >= -h);
        const M use_neg = ~in & (neg < neg_wanted);
        z[k] = in ? v : (use_neg ? -inf : inf);
        neg -= use_neg;
      }
    for (int e = 0; e < kNetwork.size; ++e) {
      V& a = z[kNetwork.i[e]];
      V& b = z[kNetwork.j[e]];
      const V lo = vmin(a, b), hi = vmax(a, b);
      a = lo;
      b = hi;
    }
    // Odd n: both middles are position 12 (0.5 (a + a) = a exactly); even n: 11 and 12.
    const V lower = (n & 1) ? z[12] : z[11];
    const V m = 0.5f * (lower + z[12]);
    for (int l = 0; l < lanes; ++l) {
      median[u + l] = m[l];
      count[u + l] = valid_centre[l] ? n[l] : 0;
    }
  }
}

}  // namespace pcavr::cloud::PCAVR_KERNEL_NS
