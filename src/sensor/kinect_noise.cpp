#include "sensor/kinect_noise.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <thread>

#include "core/rounding.hpp"
#include "core/simd.hpp"
#include "sensor/kinect_pixel_pass.hpp"
#include "sensor/kinect_quantise.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pcavr::sensor {

namespace detail {
// One reading of quantised_noisy_depths, the scalar reference of its vector lanes.
float quantised_noisy_depth(const QuantiseParams& s, double zk, double gk) {
  const double bf = s.baseline_m * s.focal_px, step_den = s.baseline_m * s.focal_px * s.subpixel, num = bf * s.subpixel;
  const double dz = zk - s.sigma_z0_m;
  const double sz = s.sigma_a_m + s.sigma_b_per_m * dz * dz, step = zk * zk / step_den;
  const double zn = zk + std::sqrt(std::max(sz * sz - step * step / 12.0, 0.0)) * gk;
  const double dq = round_half_away(bf / zn * s.subpixel);
  return static_cast<float>(dq > 0 ? num / dq : 0.0);
}


}  // namespace detail

namespace {

// Unit-variance normal deviates by inverse CDF at 2^16 equiprobable levels (tails to ~4.3 sigma),
// rescaled to exactly unit variance: 4 deviates per 64-bit draw, cheap enough for 300k pixels.
struct NormalTable {
  std::array<float, 65536> v{};
  NormalTable() {
    double ss = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double p = (static_cast<double>(i) + 0.5) / static_cast<double>(v.size());
      // Acklam's rational approximation of the normal quantile, polished by one Newton step.
      double x = inv_norm(p);
      const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
      x -= e * std::sqrt(2 * M_PI) * std::exp(0.5 * x * x);
      v[i] = static_cast<float>(x);
      ss += x * x;
    }
    const double scale = 1.0 / std::sqrt(ss / static_cast<double>(v.size()));
    for (auto& x : v) x = static_cast<float>(x * scale);
  }
  static double inv_norm(double p) {
    static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                               1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
    static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                               6.680131188771972e+01, -1.328068155288572e+01};
    static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                               -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
    static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                               3.754408661907416e+00};
    const double pl = 0.02425;
    if (p < pl) {
      const double q = std::sqrt(-2 * std::log(p));
      return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
             ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    }
    if (p > 1 - pl) return -inv_norm(1 - p);
    const double q = p - 0.5, r = q * q;
    return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
           (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
};

const NormalTable& normal_table() {
  static const NormalTable t;
  return t;
}

// xoshiro256** (Blackman & Vigna), seeded from the caller's Rng.
struct FastRng {
  std::uint64_t s[4];
  explicit FastRng(std::uint64_t seed) {
    for (int i = 0; i < 4; ++i) s[i] = mix_seed(seed, static_cast<std::uint64_t>(i));
  }
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t next() {
    const std::uint64_t r = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return r;
  }
};

// A row's draws, two 64-bit numbers per pixel: three normal deviates (lateral u, lateral v,
// axial) and a uniform k / 2^24 (edge dropouts), k its 24-bit integer.
struct RowDraws {
  std::vector<float> n0, n1, n2;
  std::vector<std::uint32_t> k;
  explicit RowDraws(std::size_t w) : n0(w), n1(w), n2(w), k(w) {}
  void draw(FastRng& g, const NormalTable& t) {
    for (std::size_t u = 0; u < n0.size(); ++u) {
      const std::uint64_t a = g.next(), b = g.next();
      n0[u] = t.v[a & 0xFFFF];
      n1[u] = t.v[(a >> 16) & 0xFFFF];
      n2[u] = t.v[(a >> 32) & 0xFFFF];
      k[u] = static_cast<std::uint32_t>(b >> 40);
    }
  }
};

// uniform < p exactly when k < this: uniform = k / 2^24 with integer k < 2^24, so k < p 2^24,
// and for an integer k that is k < ceil(p 2^24) (the scaling by 2^24 is exact).
std::uint32_t dropout_below(double p) {
  if (!(p > 0)) return 0;
  if (p >= 1) return 1u << 24;
  return static_cast<std::uint32_t>(std::ceil(p * 16777216.0));
}

// Axial noise and disparity quantisation of n readings (clean depth z, normal deviate g), as
// axial_sigma_m, disparity_step_m and quantise_depth_m compute them, operation for operation:
// two readings at a time in SSE2 lanes (a lane's division and square root are the scalar ones),
// the divisions and square root being most of a reading's time.
void quantised_noisy_depths(const KinectNoiseSettings& s, const float* z, const float* g, float* out, std::size_t n,
                            bool wide) {
  static const detail::QuantiseFn avx512 = detail::quantised_noisy_depths_avx512();
  const detail::QuantiseParams p{s.sigma_z0_m, s.sigma_a_m, s.sigma_b_per_m, s.baseline_m, s.focal_px, s.subpixel};
  std::size_t k = wide && avx512 ? avx512(p, z, g, out, n) : 0;
  const double bf = s.baseline_m * s.focal_px, step_den = s.baseline_m * s.focal_px * s.subpixel, num = bf * s.subpixel;
  const auto one = [&](std::size_t k) {
    const double zk = z[k], dz = zk - s.sigma_z0_m;
    const double sz = s.sigma_a_m + s.sigma_b_per_m * dz * dz, step = zk * zk / step_den;
    const double zn = zk + std::sqrt(std::max(sz * sz - step * step / 12.0, 0.0)) * g[k];
    const double dq = round_half_away(bf / zn * s.subpixel);
    out[k] = static_cast<float>(dq > 0 ? num / dq : 0.0);
  };
#if defined(__SSE2__)
  const __m128d z0 = _mm_set1_pd(s.sigma_z0_m), a = _mm_set1_pd(s.sigma_a_m), b = _mm_set1_pd(s.sigma_b_per_m);
  const __m128d den = _mm_set1_pd(step_den), twelve = _mm_set1_pd(12.0), zero = _mm_setzero_pd(), vbf = _mm_set1_pd(bf);
  const __m128d sub = _mm_set1_pd(s.subpixel), vnum = _mm_set1_pd(num), half = _mm_set1_pd(0.5), mhalf = _mm_set1_pd(-0.5);
  const __m128d unit = _mm_set1_pd(1.0), sign = _mm_set1_pd(-0.0), limit = _mm_set1_pd(2147483647.0);
  for (; k + 2 <= n; k += 2) {
    const __m128d zk = _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(z + k))));
    const __m128d gk = _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(g + k))));
    const __m128d dz = _mm_sub_pd(zk, z0);
    const __m128d sz = _mm_add_pd(a, _mm_mul_pd(_mm_mul_pd(b, dz), dz));
    const __m128d step = _mm_div_pd(_mm_mul_pd(zk, zk), den);
    const __m128d var = _mm_sub_pd(_mm_mul_pd(sz, sz), _mm_div_pd(_mm_mul_pd(step, step), twelve));
    const __m128d zn = _mm_add_pd(zk, _mm_mul_pd(_mm_sqrt_pd(_mm_max_pd(zero, var)), gk));  // max(0, v): std::max(v, 0.0)
    const __m128d x = _mm_mul_pd(_mm_div_pd(vbf, zn), sub);
    if (_mm_movemask_pd(_mm_cmplt_pd(_mm_andnot_pd(sign, x), limit)) != 3) {  // outside int32 (or NaN): scalar
      one(k);
      one(k + 1);
      continue;
    }
    // round_half_away in both lanes: truncation, then one up or down at a half, the sign of x kept.
    const __m128d t = _mm_cvtepi32_pd(_mm_cvttpd_epi32(x)), f = _mm_sub_pd(x, t);
    const __m128d up = _mm_and_pd(_mm_cmpge_pd(f, half), unit), down = _mm_and_pd(_mm_cmple_pd(f, mhalf), unit);
    const __m128d r = _mm_add_pd(t, _mm_sub_pd(up, down));
    const __m128d dq = _mm_or_pd(_mm_andnot_pd(sign, r), _mm_and_pd(sign, x));
    const __m128d q = _mm_and_pd(_mm_cmpgt_pd(dq, zero), _mm_div_pd(vnum, dq));  // dq > 0 ? num / dq : 0
    _mm_storel_epi64(reinterpret_cast<__m128i*>(out + k), _mm_castps_si128(_mm_cvtpd_ps(q)));
  }
#endif
  for (; k < n; ++k) one(k);
}

}  // namespace

namespace {
bool wide_lanes = true;
}
void set_kinect_noise_wide_lanes(bool on) { wide_lanes = on; }
bool kinect_noise_wide_lanes() { return wide_lanes; }

double axial_sigma_m(const KinectNoiseSettings& s, double z_m) {
  const double dz = z_m - s.sigma_z0_m;
  return s.sigma_a_m + s.sigma_b_per_m * dz * dz;
}

double disparity_step_m(const KinectNoiseSettings& s, double z_m) {
  return z_m * z_m / (s.baseline_m * s.focal_px * s.subpixel);
}

double quantise_depth_m(const KinectNoiseSettings& s, double z_m) {
  if (!(z_m > 0)) return 0;
  const double bf = s.baseline_m * s.focal_px;
  const double d_steps = std::round(bf / z_m * s.subpixel);  // disparity in 1/subpixel px
  return d_steps > 0 ? bf * s.subpixel / d_steps : 0.0;
}

NoiseCounts apply_kinect_noise(const cloud::DepthImage& clean, const cloud::Intrinsics& K,
                               const KinectNoiseSettings& s, Rng& rng, cloud::DepthImage& out,
                               std::vector<std::int32_t>* source_pixel, int threads) {
  const int W = clean.width, H = clean.height;
  out.width = W;
  out.height = H;
  out.z_m.assign(clean.z_m.size(), 0.0f);
  NoiseCounts c;
  if (source_pixel) source_pixel->assign(clean.z_m.size(), -1);
  const float zmin = static_cast<float>(s.min_range_m), zmax = static_cast<float>(s.max_range_m);
  // By value: through references the scatter below reloaded the bounds at every reading.
  auto in_range = [zmin, zmax](float z) { return std::isfinite(z) && z >= zmin && z <= zmax; };
  const std::uint64_t seed = rng();
  if (!s.enabled) {
    for (std::size_t i = 0; i < clean.z_m.size(); ++i) {
      const float z = clean.z_m[i];
      if (!(std::isfinite(z) && z > 0)) continue;
      ++c.valid_in;
      if (!in_range(z)) {
        ++c.out_of_range;
        continue;
      }
      out.z_m[i] = z;
      if (source_pixel) (*source_pixel)[i] = static_cast<std::int32_t>(i);
      ++c.valid_out;
    }
    return c;
  }

  const NormalTable& table = normal_table();
  const bool wide = kinect_noise_wide_lanes() && cpu_simd_level() == SimdLevel::kAvx512;  // else SSE2 only
  const float edge = static_cast<float>(s.edge_jump_m);
  const double cos_grazing = std::cos(s.grazing_deg * M_PI / 180.0);
  const float lat = static_cast<float>(s.lateral_sigma_px);
  auto Z = [&](int u, int v) { return clean.z_m[static_cast<std::size_t>(v) * W + u]; };
  const float cos2_grazing = static_cast<float>(cos_grazing * cos_grazing);
  std::vector<float> ax(static_cast<std::size_t>(W)), by(static_cast<std::size_t>(H));
  for (int u = 0; u < W; ++u) ax[u] = static_cast<float>((u - K.cx_px) / K.fx_px);
  for (int v = 0; v < H; ++v) by[v] = static_cast<float>((v - K.cy_px) / K.fy_px);
  const std::uint32_t drop_below = dropout_below(s.edge_dropout_prob);
  static const detail::PixelPassFn pixel_pass_avx512 = detail::pixel_pass_avx512();
  const detail::PixelPassParams lanes{clean.z_m.data(), W, H, zmin, zmax, edge, lat, cos2_grazing, drop_below, ax.data(), by.data()};
  // Rows v0, v0 + step, ... into `total`. Each row has its own generator stream (seed, row), so
  // the result does not depend on how rows are split between threads; interleaved rows share the
  // work evenly (the table fills the lower half of the image, the far walls the upper).
  auto rows = [&](int v0, int step, NoiseCounts& total) {
  NoiseCounts c;  // counted locally: the two threads' counters must not share a cache line
  // The row's surviving readings, noised in a second pass: its chain of square root, division,
  // rounding and division is the pixel's longest, and a loop of nothing else overlaps it across
  // pixels (the first pass's branches kept the processor from it). Same operations, same result.
  std::vector<std::uint32_t> at(static_cast<std::size_t>(W)), src(static_cast<std::size_t>(W));  // output pixel, its clean pixel
  std::vector<float> zr(static_cast<std::size_t>(W)), gr(static_cast<std::size_t>(W)), zq(static_cast<std::size_t>(W));  // clean z, deviate, noisy z
  RowDraws d(static_cast<std::size_t>(W));
  for (int v = v0; v < H; v += step) {
    std::size_t kept = 0;
    FastRng g(mix_seed(seed, static_cast<std::uint64_t>(v)));
    d.draw(g, table);  // drawn for every pixel so the stream does not depend on content
    int u = 0;
    if (wide && pixel_pass_avx512) {
      detail::PixelPassCounts pc;
      u = pixel_pass_avx512(lanes, v, {d.n0.data(), d.n1.data(), d.n2.data(), d.k.data()}, at.data(), src.data(), zr.data(),
                            gr.data(), kept, pc);
      c.valid_in += pc.valid_in;
      c.out_of_range += pc.out_of_range;
      c.edge_dropouts += pc.edge_dropouts;
      c.grazing_dropouts += pc.grazing_dropouts;
    }
    for (; u < W; ++u) {  // the scalar pass: the reference of the lanes, and the row's rest
      const std::size_t i = static_cast<std::size_t>(v) * W + u;
      const float zc = clean.z_m[i];
      if (!(std::isfinite(zc) && zc > 0)) continue;
      ++c.valid_in;
      // Lateral noise: the reading comes from a jittered pixel (nearest neighbour).
      const int us = std::clamp(u + nearbyint_to_int(lat * d.n0[u]), 0, W - 1);
      const int vs = std::clamp(v + nearbyint_to_int(lat * d.n1[u]), 0, H - 1);
      const float z = Z(us, vs);
      if (!(std::isfinite(z) && z > 0)) continue;
      if (!in_range(z)) {
        ++c.out_of_range;
        continue;
      }
      // Dropouts at depth discontinuities (the projected pattern is shadowed or split there).
      if (us > 0 && us < W - 1 && vs > 0 && vs < H - 1) {
        const float zl = Z(us - 1, vs), zr = Z(us + 1, vs), zu = Z(us, vs - 1), zd = Z(us, vs + 1);
        const bool is_edge = std::abs(zl - z) > edge || std::abs(zr - z) > edge || std::abs(zu - z) > edge ||
                             std::abs(zd - z) > edge;
        if (is_edge && d.k[u] < drop_below) {
          ++c.edge_dropouts;
          continue;
        }
        // Grazing incidence: angle between the viewing ray and the surface normal from the
        // central differences of the back-projected neighbours, p = (a z, b z, z) with
        // a = (u - cx) / fx, b = (v - cy) / fy.
        if (!is_edge) {
          const float a0 = ax[us], b0 = by[vs];
          const float dxx = ax[us + 1] * zr - ax[us - 1] * zl, dxy = b0 * (zr - zl), dxz = zr - zl;
          const float dyx = a0 * (zd - zu), dyy = by[vs + 1] * zd - by[vs - 1] * zu, dyz = zd - zu;
          const float nx = dxy * dyz - dxz * dyy, ny = dxz * dyx - dxx * dyz, nz = dxx * dyy - dxy * dyx;
          const float dot = nx * a0 + ny * b0 + nz;
          const float nn2 = nx * nx + ny * ny + nz * nz, rr2 = a0 * a0 + b0 * b0 + 1.0f;
          if (nn2 > 0 && dot * dot < cos2_grazing * nn2 * rr2) {
            ++c.grazing_dropouts;
            continue;
          }
        }
      }
      at[kept] = static_cast<std::uint32_t>(i);
      src[kept] = static_cast<std::uint32_t>(static_cast<std::size_t>(vs) * W + us);
      zr[kept] = z;
      gr[kept++] = d.n2[u];
    }
    // Axial noise, then disparity quantisation. sigma_z(z) was measured on quantised Kinect
    // output, so the Gaussian part is sigma_g^2 = sigma_z^2 - step^2/12 and the total matches.
    if (s.quantise) {
      quantised_noisy_depths(s, zr.data(), gr.data(), zq.data(), kept, wide);
    } else {
      for (std::size_t k = 0; k < kept; ++k) zq[k] = static_cast<float>(zr[k] + axial_sigma_m(s, zr[k]) * gr[k]);
    }
    // The outputs' pointers and the counts held in locals: through the captured references the
    // compiler reloaded them at every reading.
    float* const zout = out.z_m.data();
    std::int32_t* const from = source_pixel ? source_pixel->data() : nullptr;
    std::size_t valid_out = 0, out_of_range = 0;
    for (std::size_t k = 0; k < kept; ++k) {
      const float zo = zq[k];
      if (!in_range(zo)) {
        ++out_of_range;
        continue;
      }
      zout[at[k]] = zo;
      if (from) from[at[k]] = static_cast<std::int32_t>(src[k]);
      ++valid_out;
    }
    c.valid_out += valid_out;
    c.out_of_range += out_of_range;
  }
  total = c;
  };
  if (threads > 1 && H >= 64) {
    NoiseCounts c2;
    std::thread worker([&] { rows(1, 2, c2); });
    rows(0, 2, c);
    worker.join();
    c.valid_in += c2.valid_in;
    c.out_of_range += c2.out_of_range;
    c.edge_dropouts += c2.edge_dropouts;
    c.grazing_dropouts += c2.grazing_dropouts;
    c.valid_out += c2.valid_out;
  } else {
    rows(0, 1, c);
  }
  return c;
}

}  // namespace pcavr::sensor
