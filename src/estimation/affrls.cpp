#include "estimation/affrls.hpp"

#include <algorithm>
#include <string>

namespace pcavr::estimation {

void AffrlsSettings::validate(const char* prefix) const {
  const std::string p(prefix);
  rls.validate((p + ".rls").c_str());
  require_range(window, 2, 1e6, (p + ".window").c_str());
  require_range(beta_factor, 1, 100, (p + ".beta_factor").c_str());
  require_range(lambda_reset, 0, 1, (p + ".lambda_reset").c_str(), true);
  require_range(lambda_max, lambda_reset, 1, (p + ".lambda_max").c_str());
  require_range(variance_floor_N2, 0, 1e6, (p + ".variance_floor_N2").c_str(), true);
  require_range(variance_samples, 1, 1e9, (p + ".variance_samples").c_str());
}

AffrlsState affrls_init(const AffrlsSettings& s) {
  AffrlsState st;
  st.rls = ewrls_init(s.rls);
  st.lambda = s.lambda_reset;
  st.var_e_N2 = s.variance_floor_N2;
  st.phi_s.assign(static_cast<std::size_t>(s.window), Vec3::Zero());
  st.y_N.assign(static_cast<std::size_t>(s.window), 0.0);
  return st;
}

double affrls_update(const AffrlsSettings& s, AffrlsState& st, const Vec3& phi, double y_N) {
  // Algorithm line 1: θ_c = EWRLS(Y, X, λ), one step of eq. (15)-(17) with the current λ.
  const double e_prior = ewrls_update(s.rls, st.lambda, st.rls, phi, y_N);
  if (!std::isfinite(e_prior) || !phi.allFinite()) return e_prior;
  const Vec3 phi_s = phi.cwiseQuotient(s.rls.scale.s);
  st.phi_s[static_cast<std::size_t>(st.head)] = phi_s;
  st.y_N[static_cast<std::size_t>(st.head)] = y_N;
  st.head = (st.head + 1) % s.window;
  if (st.count < s.window) ++st.count;
  // Lines 2-5, paper 001 eq. (18): e(i) = Y(i) − θ_cᵀφ(i) over the last L samples; E = eᵀe / L.
  double sum_sq = 0;
  for (int i = 0; i < st.count; ++i) {
    const double e = st.y_N[static_cast<std::size_t>(i)] - st.rls.theta_s.dot(st.phi_s[static_cast<std::size_t>(i)]);
    sum_sq += e * e;
  }
  st.E_N2 = sum_sq / st.count;
  // β = (4–6)·Var{e}: Var{e} a slow, clipped average of E (see the header).
  st.beta_N2 = s.beta_factor * st.var_e_N2;
  const bool was_detected = st.detected;
  st.detected = st.count == s.window && st.E_N2 > st.beta_N2;
  st.var_e_N2 += (std::min(st.E_N2, st.beta_N2) - st.var_e_N2) / s.variance_samples;
  st.var_e_N2 = std::max(st.var_e_N2, s.variance_floor_N2);
  // Lines 6-12: reset λ on a detected change, else raise it by 0.08/L per step up to 0.98.
  if (st.detected) {
    st.lambda = s.lambda_reset;
    ++st.detections;
    if (!was_detected) ++st.change_events;
  } else if (st.lambda < s.lambda_max) {
    st.lambda = std::min(st.lambda + (s.lambda_max - s.lambda_reset) / s.window, s.lambda_max);
  } else {
    st.lambda = s.lambda_max;
  }
  return e_prior;
}

}  // namespace pcavr::estimation
