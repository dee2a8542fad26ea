#include "estimation/bsls.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <string>

namespace pcavr::estimation {

void BslsSettings::validate(const char* prefix) const {
  const std::string p(prefix);
  require_range(window, 3, 1e7, (p + ".window").c_str());
  require_range(solve_every, 1, 1e7, (p + ".solve_every").c_str());
  require_range(ridge, 0, 1e6, (p + ".ridge").c_str());
  require_range(min_rcond, 0, 1, (p + ".min_rcond").c_str());
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(initial_theta[i])) throw InputError(p + ".initial_theta: expected three finite numbers");
  require_positive(scale.s, (p + ".regressor_scale").c_str());
}

BslsState bsls_init(const BslsSettings& s) {
  BslsState st;
  st.phi_s.assign(static_cast<std::size_t>(s.window), Vec3::Zero());
  st.y_N.assign(static_cast<std::size_t>(s.window), 0.0);
  st.theta_s = s.initial_theta.cwiseProduct(s.scale.s);
  return st;
}

double bsls_update(const BslsSettings& s, BslsState& st, const Vec3& phi, double y_N) {
  const Vec3 phi_s = phi.cwiseQuotient(s.scale.s);
  const double e = y_N - st.theta_s.dot(phi_s);
  if (!std::isfinite(e) || !phi_s.allFinite()) return e;
  st.phi_s[static_cast<std::size_t>(st.head)] = phi_s;
  st.y_N[static_cast<std::size_t>(st.head)] = y_N;
  st.head = (st.head + 1) % s.window;
  if (st.count < s.window) ++st.count;
  ++st.samples;
  if (st.count < 3 || st.samples % s.solve_every != 0) return e;
  // Normal equations over the window: A = Σ φφᵀ + δN·I, r = Σ φY (scaled coordinates).
  Mat3 A = Mat3::Zero();
  Vec3 r = Vec3::Zero();
  for (int i = 0; i < st.count; ++i) {
    const Vec3& p = st.phi_s[static_cast<std::size_t>(i)];
    A.selfadjointView<Eigen::Lower>().rankUpdate(p);
    r += p * st.y_N[static_cast<std::size_t>(i)];
  }
  A.diagonal().array() += s.ridge * st.count;
  A = A.selfadjointView<Eigen::Lower>();
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(A, Eigen::EigenvaluesOnly);
  const Vec3 ev = eig.eigenvalues();  // ascending
  if (!(ev[2] > 0) || ev[0] < s.min_rcond * ev[2]) {
    ++st.held_solves;
    return e;
  }
  st.theta_s = A.ldlt().solve(r);
  return e;
}

}  // namespace pcavr::estimation
