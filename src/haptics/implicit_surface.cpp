#include "haptics/implicit_surface.hpp"

#include <algorithm>
#include <cmath>

namespace pcavr::haptics {

namespace {

// paper 000 eq. (3)-(4) for one point relative to q: returns W and adds W*(p - q) to the sums.
inline double wendland_term(double dx, double dy, double dz, double inv_R) {
  // paper 000 eq. (3): r(p) = |REE - p|
  const double t = std::sqrt(dx * dx + dy * dy + dz * dz) * inv_R;
  // paper 000 eq. (4): Wendland weight (clamped at R: the index filter is in float)
  const double a = t < 1.0 ? 1.0 - t : 0.0;
  const double a2 = a * a;
  return a2 * a2 * a2 * (35.0 * t * t + 18.0 * t + 3.0);
}

}  // namespace

void accumulate_surface(SurfaceSums& s, const Eigen::Vector3f& q_m, double R_m, const float* x_m, const float* y_m,
                        const float* z_m, std::size_t n) {
  const double inv_R = 1.0 / R_m;
  const double qx = q_m.x(), qy = q_m.y(), qz = q_m.z();
  // Vectorised reduction (lane-wise partial sums; the order is fixed for a given block, so the
  // results are deterministic).
  double sw = 0, sx = 0, sy = 0, sz = 0;
  float lx = s.lo_m.x(), ly = s.lo_m.y(), lz = s.lo_m.z(), hx = s.hi_m.x(), hy = s.hi_m.y(), hz = s.hi_m.z();
#pragma omp simd reduction(+ : sw, sx, sy, sz)
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x_m[i] - qx, dy = y_m[i] - qy, dz = z_m[i] - qz;
    const double w = wendland_term(dx, dy, dz, inv_R);
    sw += w;
    sx += w * dx;
    sy += w * dy;
    sz += w * dz;
  }
  // paper 000 eq. (7): X/Y/Z_lim of the points used
  for (std::size_t j = 0; j < n; ++j) {
    lx = std::min(lx, x_m[j]);
    ly = std::min(ly, y_m[j]);
    lz = std::min(lz, z_m[j]);
    hx = std::max(hx, x_m[j]);
    hy = std::max(hy, y_m[j]);
    hz = std::max(hz, z_m[j]);
  }
  s.w += sw;
  s.w_rel += Vec3(sx, sy, sz);
  s.lo_m = Eigen::Vector3f(lx, ly, lz);
  s.hi_m = Eigen::Vector3f(hx, hy, hz);
  s.n += static_cast<std::uint32_t>(n);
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
