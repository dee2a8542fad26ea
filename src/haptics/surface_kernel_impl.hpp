// The implicit-surface kernel's body, included by each kernel_*.cpp inside its own namespace
// (PCAVR_KERNEL_NS) and compiled there with that file's instruction set. No include guard: one
// inclusion per translation unit, by design.
//
// The kernel works in float, like the cloud, on the 16 lanes of detail::SurfaceLanes: in native
// vectors of kW lanes (SSE 4, AVX2 8, AVX-512 16), one pass over the run per kW-lane slice. The
// sums of W and W (p - q) are kept in double: `precise` converts each term as it is added (the
// sums then do not depend on how the points are split into runs, to ~1e-15); otherwise the lanes
// sum in float (3x faster, ~1e-7 relative) and SurfaceAccumulator::totals() converts once. Point
// j of a run always lands in lane j mod 16, every operation is IEEE-exact per lane and the kernel
// files are built without FMA contraction, so the sums are bit-identical whichever build runs.
#if defined(__SSE__)
#include <immintrin.h>
#endif

#include <cstdint>
#include <cstring>
#include <limits>

namespace pcavr::haptics::PCAVR_KERNEL_NS {

#include "core/simd_lanes_impl.hpp"
constexpr int kL = detail::kSurfaceLanes;
using D = double __attribute__((vector_size(4 * kW)));  // half a V's lanes, in double

// Correctly rounded square root of every lane (the hardware instruction of each level).
[[gnu::always_inline]] inline V vsqrt(V x) {
#if defined(__AVX512F__)
  const __m512 r = _mm512_sqrt_ps(load<__m512>(&x));
  return load<V>(&r);
#elif defined(__AVX__)
  const __m256 r = _mm256_sqrt_ps(load<__m256>(&x));
  return load<V>(&r);
#elif defined(__SSE__)
  const __m128 r = _mm_sqrt_ps(load<__m128>(&x));
  return load<V>(&r);
#else
  for (int l = 0; l < kW; ++l) x[l] = __builtin_sqrtf(x[l]);
  return x;
#endif
}

// Lanes kW/2 apart in double: sums[0] holds lanes [0, kW/2) of a slice, sums[1] the rest.
struct Sum2 {
  D s[2];
  [[gnu::always_inline]] void add(const V& v) {
#if defined(__AVX512F__)
    s[0] += __builtin_convertvector(__builtin_shufflevector(v, v, 0, 1, 2, 3, 4, 5, 6, 7), D);
    s[1] += __builtin_convertvector(__builtin_shufflevector(v, v, 8, 9, 10, 11, 12, 13, 14, 15), D);
#elif defined(__AVX__)
    s[0] += __builtin_convertvector(__builtin_shufflevector(v, v, 0, 1, 2, 3), D);
    s[1] += __builtin_convertvector(__builtin_shufflevector(v, v, 4, 5, 6, 7), D);
#else
    s[0] += __builtin_convertvector(__builtin_shufflevector(v, v, 0, 1), D);
    s[1] += __builtin_convertvector(__builtin_shufflevector(v, v, 2, 3), D);
#endif
  }
};

[[gnu::always_inline]] inline Sum2 load_sum(const double* p) { return {{load<D>(p), load<D>(p + kW / 2)}}; }
[[gnu::always_inline]] inline void store_sum(double* p, const Sum2& v) { store(p, v.s[0]), store(p + kW / 2, v.s[1]); }

// One kW-lane slice of the lane sums, held in registers during a pass: the double sums (precise)
// or the float ones.
struct Slice {
  Sum2 w, x, y, z;
  V fw, fx, fy, fz;
  V lx, ly, lz, hx, hy, hz;
  M n;
};

template <bool kPrecise>
[[gnu::always_inline]] inline Slice load_slice(const detail::SurfaceLanes& a, int k) {
  Slice s;
  if constexpr (kPrecise) {
    s.w = load_sum(a.w + k), s.x = load_sum(a.x + k), s.y = load_sum(a.y + k), s.z = load_sum(a.z + k);
  } else {
    s.fw = load<V>(a.fw + k), s.fx = load<V>(a.fx + k), s.fy = load<V>(a.fy + k), s.fz = load<V>(a.fz + k);
  }
  s.lx = load<V>(a.lo[0] + k), s.ly = load<V>(a.lo[1] + k), s.lz = load<V>(a.lo[2] + k);
  s.hx = load<V>(a.hi[0] + k), s.hy = load<V>(a.hi[1] + k), s.hz = load<V>(a.hi[2] + k);
  s.n = load<M>(a.n + k);
  return s;
}

template <bool kPrecise>
[[gnu::always_inline]] inline void store_slice(detail::SurfaceLanes& a, int k, const Slice& s) {
  if constexpr (kPrecise) {
    store_sum(a.w + k, s.w), store_sum(a.x + k, s.x), store_sum(a.y + k, s.y), store_sum(a.z + k, s.z);
  } else {
    store(a.fw + k, s.fw), store(a.fx + k, s.fx), store(a.fy + k, s.fy), store(a.fz + k, s.fz);
  }
  store(a.lo[0] + k, s.lx), store(a.lo[1] + k, s.ly), store(a.lo[2] + k, s.lz);
  store(a.hi[0] + k, s.hx), store(a.hi[1] + k, s.hy), store(a.hi[2] + k, s.hz);
  store(a.n + k, s.n);
}

// Adds kW points; `in` masks the lanes that count (-1) against padding (0).
template <bool kPrecise>
[[gnu::always_inline]] inline void add(Slice& a, const V& px, const V& py, const V& pz, M in, const V& qx, const V& qy, const V& qz,
                                       const V& inv_R, const V& r2, bool filter) {
  const V dx = px - qx, dy = py - qy, dz = pz - qz;
  const V d2 = dx * dx + dy * dy + dz * dz;
  // The neighbour test of cloud::within_radius(), evaluated the same way.
  if (filter) in &= d2 <= r2;
  // paper 000 eq. (3): r(p) = |REE - p|, as t = r / R
  const V t = vsqrt(d2) * inv_R;
  // paper 000 eq. (4): Wendland weight, zero at and beyond R
  const V one = splat(1.0f), zero = splat(0.0f);
  const V b = t < one ? one - t : zero;
  const V b2 = b * b;
  const V w = in ? b2 * b2 * b2 * (splat(35.0f) * t * t + splat(18.0f) * t + splat(3.0f)) : zero;
  // paper 000 eq. (5)-(6): the sums of W and W (p - q)
  if constexpr (kPrecise) {
    a.w.add(w), a.x.add(w * dx), a.y.add(w * dy), a.z.add(w * dz);
  } else {
    a.fw += w, a.fx += w * dx, a.fy += w * dy, a.fz += w * dz;
  }
  a.n -= in;
  // paper 000 eq. (7): X/Y/Z_lim of the points used
  const V big = splat(std::numeric_limits<float>::max());
  const V mx = in ? px : big, my = in ? py : big, mz = in ? pz : big;
  a.lx = mx < a.lx ? mx : a.lx;
  a.ly = my < a.ly ? my : a.ly;
  a.lz = mz < a.lz ? mz : a.lz;
  const V Mx = in ? px : -big, My = in ? py : -big, Mz = in ? pz : -big;
  a.hx = Mx > a.hx ? Mx : a.hx;
  a.hy = My > a.hy ? My : a.hy;
  a.hz = Mz > a.hz ? Mz : a.hz;
}

template <bool kPrecise>
void accumulate_as(detail::SurfaceLanes& lanes, const float q_m[3], float inv_R_per_m, bool filter, float r2_m2, const float* x_m,
                   const float* y_m, const float* z_m, std::size_t n) {
  const V inv_R = splat(inv_R_per_m), r2 = splat(r2_m2);
  const V qx = splat(q_m[0]), qy = splat(q_m[1]), qz = splat(q_m[2]);
  const M all = M{} - 1;
  const std::size_t full = n / kL * kL;
  // The last, partial group through a padded copy; the padding lanes are masked out.
  alignas(64) float tx[kL] = {}, ty[kL] = {}, tz[kL] = {};
  alignas(64) std::int32_t tv[kL] = {};
  for (std::size_t j = full; j < n; ++j) tx[j - full] = x_m[j], ty[j - full] = y_m[j], tz[j - full] = z_m[j], tv[j - full] = -1;
  for (int k = 0; k < kL; k += kW) {
    if (full == 0 && static_cast<std::size_t>(k) >= n) break;  // slices of padding only
    Slice a = load_slice<kPrecise>(lanes, k);
    for (std::size_t i = 0; i < full; i += kL)
      add<kPrecise>(a, load<V>(x_m + i + k), load<V>(y_m + i + k), load<V>(z_m + i + k), all, qx, qy, qz, inv_R, r2, filter);
    if (full + k < n) add<kPrecise>(a, load<V>(tx + k), load<V>(ty + k), load<V>(tz + k), load<M>(tv + k), qx, qy, qz, inv_R, r2, filter);
    store_slice<kPrecise>(lanes, k, a);
  }
}

void accumulate(detail::SurfaceLanes& lanes, const float q_m[3], float inv_R_per_m, bool filter, float r2_m2, bool precise,
                const float* x_m, const float* y_m, const float* z_m, std::size_t n) {
  if (precise) {
    accumulate_as<true>(lanes, q_m, inv_R_per_m, filter, r2_m2, x_m, y_m, z_m, n);
  } else {
    accumulate_as<false>(lanes, q_m, inv_R_per_m, filter, r2_m2, x_m, y_m, z_m, n);
  }
}

}  // namespace pcavr::haptics::PCAVR_KERNEL_NS
