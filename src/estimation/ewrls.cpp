#include "estimation/ewrls.hpp"

#include <algorithm>
#include <string>

namespace pcavr::estimation {

void EwrlsSettings::validate(const char* prefix) const {
  const std::string p(prefix);
  require_range(lambda, 0.0, 1.0, (p + ".lambda").c_str(), /*lo_open=*/true);
  require_range(initial_covariance, 0.0, 1e12, (p + ".initial_covariance").c_str(), true);
  require_range(trace_max, 0.0, 1e15, (p + ".trace_max").c_str(), true);
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(initial_theta[i])) throw InputError(p + ".initial_theta: expected three finite numbers");
  require_positive(scale.s, (p + ".regressor_scale").c_str());
}

RlsState ewrls_init(const EwrlsSettings& s) {
  RlsState st;
  st.theta_s = s.initial_theta.cwiseProduct(s.scale.s);
  st.P = s.initial_covariance * Mat3::Identity();
  return st;
}

double ewrls_update(const EwrlsSettings& s, double lambda, RlsState& st, const Vec3& phi, double y_N) {
  const Vec3 phi_s = phi.cwiseQuotient(s.scale.s);
  const double e = y_N - st.theta_s.dot(phi_s);  // a-priori error Y(n) − θ̂ᵀ(n−1)φ(n)
  if (!std::isfinite(e) || !phi_s.allFinite()) return e;  // bad sample: skip, keep the estimate
  const Vec3 Pphi = st.P * phi_s;
  // paper 001 eq. (16): k(n) = P(n−1)φ(n) / (λ + φᵀ(n)P(n−1)φ(n))
  const Vec3 k = Pphi / (lambda + phi_s.dot(Pphi));
  // paper 001 eq. (15): θ̂(n) = θ̂(n−1) + k(n)·e
  st.theta_s += k * e;
  // paper 001 eq. (17): P(n) = λ⁻¹ (P(n−1) − k(n)φᵀ(n)P(n−1)), with the bounded-trace guard on λ
  Mat3 P_plus = st.P - k * Pphi.transpose();
  P_plus = 0.5 * (P_plus + P_plus.transpose());
  const double lambda_eff = std::clamp(P_plus.trace() / s.trace_max, lambda, 1.0);
  if (lambda_eff > lambda) ++st.guard_steps;
  st.P = P_plus / lambda_eff;
  ++st.updates;
  return e;
}

}  // namespace pcavr::estimation
