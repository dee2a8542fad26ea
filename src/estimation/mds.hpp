#pragma once
// The mass-damper-spring (MDS) contact model of paper 001 and its regression form.
//
//   paper 001 eq. (14): f_contact = m·ẍ + b·ẋ + k·x + ε
//   θ = [m b k]ᵀ (kg, N·s/m, N/m),  φ = [ẍ ẋ x]ᵀ (m/s², m/s, m),  Y = f_contact (N) = θᵀφ + ε
//
// x is the displacement of the contact surface along the pressing direction from where contact
// began (positive into the object), ẋ and ẍ its derivatives; f is the force the tool exerts on
// the object along that direction.
//
// The three columns of φ differ by orders of magnitude (ẍ ~ 1 m/s², x ~ 0.01 m), which makes the
// covariance of a least-squares estimator ill-conditioned. Every estimator here therefore works in
// scaled coordinates φ_s = φ ./ s, θ_s = θ .* s with a fixed per-column scale s (typical magnitude
// of each regressor); this changes nothing in the maths (θ_sᵀφ_s = θᵀφ) but makes one covariance
// bound and one initial covariance meaningful for all three parameters.
#include <cmath>

#include "core/config.hpp"
#include "core/error.hpp"
#include "core/math.hpp"

namespace pcavr::estimation {

// θ = [m b k]ᵀ: mass (kg), damping (N·s/m), stiffness (N/m).
struct MdsParams {
  double mass_kg = 0;
  double damping_Ns_per_m = 0;
  double stiffness_N_per_m = 0;

  Vec3 theta() const { return {mass_kg, damping_Ns_per_m, stiffness_N_per_m}; }
  static MdsParams from_theta(const Vec3& t) { return {t[0], t[1], t[2]}; }
};

// φ = [ẍ ẋ x]ᵀ in m/s², m/s, m.
inline Vec3 mds_regressor(double x_m, double xd_m_per_s, double xdd_m_per_s2) {
  return {xdd_m_per_s2, xd_m_per_s, x_m};
}

// paper 001 eq. (14) without the noise term: f = θᵀφ (N).
inline double mds_force_N(const Vec3& theta, const Vec3& phi) { return theta.dot(phi); }

// Per-column regressor scale s = [s_ẍ s_ẋ s_x] (m/s², m/s, m), see the header comment.
struct RegressorScale {
  Vec3 s{1.0, 0.05, 0.01};

  template <class V>
  void visit(V& v) {
    v("regressor_scale", s, "typical |xdd| (m/s^2), |xd| (m/s), |x| (m): columns of phi are divided by these");
  }
};

// Throws InputError naming `key` unless every component is finite and > 0.
inline void require_positive(const Vec3& v, const char* key) {
  for (int i = 0; i < 3; ++i)
    if (!(std::isfinite(v[i]) && v[i] > 0))
      throw InputError(std::string(key) + ": expected three finite numbers > 0");
}

// Throws InputError "<key>: value <x> out of range, expected <what>" unless lo <= x <= hi
// (lo_open: lo < x). For settings built in code rather than loaded from YAML.
inline void require_range(double x, double lo, double hi, const char* key, bool lo_open = false) {
  const bool ok = std::isfinite(x) && (lo_open ? x > lo : x >= lo) && x <= hi;
  if (ok) return;
  throw InputError(std::string(key) + ": value " + std::to_string(x) + " out of range, expected " +
                   (lo_open ? "(" : "[") + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

}  // namespace pcavr::estimation
