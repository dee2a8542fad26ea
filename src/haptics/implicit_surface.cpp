#include "haptics/implicit_surface.hpp"

#include "core/simd.hpp"
#include "haptics/surface_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace pcavr::haptics {

namespace {

// The fastest kernel build this CPU runs (all give the same bits), and its level.
const auto kBuild = runnable_kernels(detail::accumulate_baseline(), detail::accumulate_avx2(), detail::accumulate_avx512()).back();
const detail::AccumulateFn kKernel = kBuild.second;

}  // namespace

std::string surface_kernel_name() { return simd_level_name(kBuild.first); }

SurfaceSums& SurfaceSums::operator+=(const SurfaceSums& o) {
  w += o.w;
  w_rel += o.w_rel;
  lo_m = lo_m.cwiseMin(o.lo_m);
  hi_m = hi_m.cwiseMax(o.hi_m);
  n += o.n;
  return *this;
}

SurfaceAccumulator::SurfaceAccumulator(const Eigen::Vector3f& q_m, double R_m, SumPrecision precision)
    : q_{q_m.x(), q_m.y(), q_m.z()}, inv_R_(static_cast<float>(1.0 / R_m)), precise_(precision == SumPrecision::kExact) {
  constexpr float kBig = std::numeric_limits<float>::max();
  for (int l = 0; l < detail::kSurfaceLanes; ++l) {
    lanes_.w[l] = lanes_.x[l] = lanes_.y[l] = lanes_.z[l] = 0.0;
    lanes_.fw[l] = lanes_.fx[l] = lanes_.fy[l] = lanes_.fz[l] = 0.0f;
    lanes_.n[l] = 0;
    for (int k = 0; k < 3; ++k) lanes_.lo[k][l] = kBig, lanes_.hi[k][l] = -kBig;
  }
}

void SurfaceAccumulator::add(const float* x_m, const float* y_m, const float* z_m, std::size_t n) {
  if (n) kKernel(lanes_, q_, inv_R_, false, 0.0f, precise_, x_m, y_m, z_m, n);
}

void SurfaceAccumulator::add_within(float r2_m2, const float* x_m, const float* y_m, const float* z_m, std::size_t n) {
  if (n) kKernel(lanes_, q_, inv_R_, true, r2_m2, precise_, x_m, y_m, z_m, n);
}

SurfaceSums SurfaceAccumulator::totals() const {
  // Lane order is fixed, so the totals are too.
  SurfaceSums s;
  for (int l = 0; l < detail::kSurfaceLanes; ++l) {
    // One of the two sets is zero: each accumulator uses one precision.
    s.w += lanes_.w[l] + lanes_.fw[l];
    s.w_rel += Vec3(lanes_.x[l] + lanes_.fx[l], lanes_.y[l] + lanes_.fy[l], lanes_.z[l] + lanes_.fz[l]);
    s.n += static_cast<std::uint32_t>(lanes_.n[l]);
    s.lo_m = s.lo_m.cwiseMin(Eigen::Vector3f(lanes_.lo[0][l], lanes_.lo[1][l], lanes_.lo[2][l]));
    s.hi_m = s.hi_m.cwiseMax(Eigen::Vector3f(lanes_.hi[0][l], lanes_.hi[1][l], lanes_.hi[2][l]));
  }
  return s;
}

void accumulate_surface(SurfaceSums& s, const Eigen::Vector3f& q_m, double R_m, const float* x_m, const float* y_m,
                        const float* z_m, std::size_t n) {
  SurfaceAccumulator a(q_m, R_m);
  a.add(x_m, y_m, z_m, n);
  s += a.totals();
}

LocalSurface surface_from_sums(const SurfaceSums& s, const Vec3& q_m, double degenerate_m) {
  LocalSurface out;
  out.points = s.n;
  out.weight = s.w;
  if (s.n == 0 || !(s.w > 0) || !std::isfinite(s.w)) return out;
  const Vec3 rel = s.w_rel / s.w;            // ep - q
  out.ep_m = q_m + rel;                      // eq. (5)
  out.lo_m = s.lo_m.cast<double>();
  out.hi_m = s.hi_m.cast<double>();
  const double len = rel.norm();             // |sum W (q - p)| / sum W
  if (!(len > degenerate_m) || !std::isfinite(len)) return out;
  out.en = -rel / len;                       // eq. (6)
  out.valid = true;
  return out;
}

bool within_local_bounds(const LocalSurface& s, const Vec3& p_m, double tol_m) {
  const Vec3 foot = p_m - implicit_value(s, p_m) * s.en;
  return (foot.array() >= s.lo_m.array() - tol_m).all() && (foot.array() <= s.hi_m.array() + tol_m).all();
}

}  // namespace pcavr::haptics
