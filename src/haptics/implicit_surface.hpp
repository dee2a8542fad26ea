#pragma once
// Point-set implicit surface (paper 000 eq. 3-7; paper 001 eq. 2-7): Wendland weights around a
// query point, the weighted centre ep, the weighted normal en and f(p) = en^T (p - ep), limited
// to the local bounds X/Y/Z_lim of the points used. Pure functions; SurfaceSums is filled by the
// engine's neighbour sinks block by block.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include "core/math.hpp"
#include "haptics/surface_kernel.hpp"

namespace pcavr::haptics {

// paper 000 eq. (4) / paper 001 eq. (3): Wendland weight of a point at distance r_m from the
// query, influence radius R_m; W(0) = 3, W(R) = 0, zero beyond R.
inline double wendland_weight(double r_m, double R_m) {
  if (!(R_m > 0) || !(r_m >= 0) || r_m > R_m) return 0.0;
  const double t = r_m / R_m;
  const double a = 1.0 - t;
  const double a2 = a * a;
  return a2 * a2 * a2 * (35.0 * t * t + 18.0 * t + 3.0);
}

// Weighted sums over the neighbours of a query point q (coordinates relative to q, for accuracy).
struct SurfaceSums {
  double w = 0;                             // sum W(p_i)
  Vec3 w_rel = Vec3::Zero();                // sum W(p_i) (p_i - q), metres
  Eigen::Vector3f lo_m = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());   // X/Y/Z_lim
  Eigen::Vector3f hi_m = Eigen::Vector3f::Constant(-std::numeric_limits<float>::max());
  std::uint32_t n = 0;                      // points within R
  SurfaceSums& operator+=(const SurfaceSums& o);
};

// The sums of one query point, gathered run by run in lanes (so that a run of points costs one
// vectorised pass, whatever the instruction set) and reduced once by totals(): eq. (3)-(4) per
// point, the sums of eq. (5)-(6) and the bounds of eq. (7).
//
// Precision: kExact sums every term in double, so the result does not depend on how the index
// splits the points into runs (back-ends agree to ~1e-15) -- what a stiff regional constraint
// needs (K = 800 N/m turns 1 nm into 0.8 uN). kFast sums in float lanes (about 3x faster,
// ~1e-7 relative, i.e. nanometres on a 5 cm query): enough for guidance, whose force changes by
// ~0.04 uN per nm.
enum class SumPrecision { kExact, kFast };

class SurfaceAccumulator {
 public:
  SurfaceAccumulator(const Eigen::Vector3f& q_m, double R_m, SumPrecision precision = SumPrecision::kExact);
  // A run of points already within R of q.
  void add(const float* x_m, const float* y_m, const float* z_m, std::size_t n);
  // A run of candidates of which only those within cloud::within_radius() of q for the squared
  // radius r2_m2 count, tested branch-free in the same pass.
  void add_within(float r2_m2, const float* x_m, const float* y_m, const float* z_m, std::size_t n);
  SurfaceSums totals() const;

 private:
  float q_[3];
  float inv_R_;
  bool precise_;
  detail::SurfaceLanes lanes_;
};

// One-off form: adds one run of points (already within R of q) to `s`.
void accumulate_surface(SurfaceSums& s, const Eigen::Vector3f& q_m, double R_m, const float* x_m, const float* y_m,
                        const float* z_m, std::size_t n);

// The build of the accumulation kernel this CPU runs: "avx512", "avx2" or "baseline" (all give
// bit-identical sums).
std::string surface_kernel_name();

struct LocalSurface {
  bool valid = false;            // some weight and a defined normal
  Vec3 ep_m = Vec3::Zero();      // eq. (5) weighted centre, metres
  Vec3 en = Vec3::UnitZ();       // eq. (6) weighted normal (unit), pointing from the points to q
  Vec3 lo_m = Vec3::Zero();      // eq. (7) X/Y/Z_lim of the points used
  Vec3 hi_m = Vec3::Zero();
  double weight = 0;             // sum of weights
  std::uint32_t points = 0;
};

// paper 000 eq. (5)-(6) / paper 001 eq. (4)-(5): ep = sum W p / sum W, en = sum W (q - p) /
// |sum W (q - p)| (= (q - ep)/|q - ep|). Invalid when no weight, or when q sits on ep (normal
// undefined; then |q - ep| < degenerate_m).
LocalSurface surface_from_sums(const SurfaceSums& s, const Vec3& q_m, double degenerate_m = 1e-9);

// paper 000 eq. (7), (9) / paper 001 eq. (6)-(7): f(p) = en^T (p - ep), the signed distance to
// the local implicit surface (iso value), metres.
inline double implicit_value(const LocalSurface& s, const Vec3& p_m) { return s.en.dot(p_m - s.ep_m); }

// paper 000 eq. (7): the surface holds only within X/Y/Z_lim; true when the foot point of p on
// the surface (p - f(p) en) lies in the bounds of the local points, widened by tol_m.
bool within_local_bounds(const LocalSurface& s, const Vec3& p_m, double tol_m);

// paper 000 eq. (18) / paper 001 eq. (9): the point on the isosurface f = offset above p,
// ep + en * offset when p is the query point itself; in general p moved along en to f = offset.
inline Vec3 project_to_isosurface(const LocalSurface& s, const Vec3& p_m, double offset_m) {
  return p_m + (offset_m - implicit_value(s, p_m)) * s.en;
}

}  // namespace pcavr::haptics
