#pragma once
// Synthetic MDS samples for the estimator tests: a multi-sine displacement with analytic
// derivatives, force from paper 001 eq. (14) with known θ, optional Gaussian force noise.
#include <cmath>
#include <numbers>
#include <random>

#include "core/rng.hpp"
#include "estimation/mds.hpp"

namespace pcavr::estimation::test {

struct SyntheticSample {
  double t_s;
  Vec3 phi;    // [ẍ ẋ x]
  double y_N;  // force
};

// x(t) = x0 + Σ a_i sin(2π f_i t + p_i): press depth 10 mm with 0.7, 1.9 and 3.7 Hz components.
inline Vec3 multisine_phi(double t) {
  constexpr double two_pi = 2 * std::numbers::pi;
  const double x0 = 0.010;
  const double a[3] = {0.003, 0.0015, 0.0008};
  const double f[3] = {0.7, 1.9, 3.7};
  const double p[3] = {0.0, 1.0, 2.0};
  double x = x0, xd = 0, xdd = 0;
  for (int i = 0; i < 3; ++i) {
    const double w = two_pi * f[i];
    x += a[i] * std::sin(w * t + p[i]);
    xd += a[i] * w * std::cos(w * t + p[i]);
    xdd -= a[i] * w * w * std::sin(w * t + p[i]);
  }
  return mds_regressor(x, xd, xdd);
}

// Force noise σ (N), seeded.
class SyntheticSource {
 public:
  SyntheticSource(double rate_hz, double noise_N, std::uint64_t seed) : dt_(1.0 / rate_hz), noise_(noise_N), rng_(make_rng(seed, 7)) {}
  SyntheticSample next(const Vec3& theta) {
    const double t = dt_ * static_cast<double>(n_++);
    const Vec3 phi = multisine_phi(t);
    double y = mds_force_N(theta, phi);
    if (noise_ > 0) y += noise_ * gauss_(rng_);
    return {t, phi, y};
  }

 private:
  double dt_;
  double noise_;
  Rng rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  long n_ = 0;
};

inline double rel_err(double est, double truth) { return std::abs(est - truth) / std::abs(truth); }

}  // namespace pcavr::estimation::test
