#pragma once
// Exponentially weighted recursive least squares (EWRLS) on the MDS model, paper 001 eq. (15)-(17),
// with a covariance wind-up guard.
//
// Wind-up guard (bounded-trace forgetting). With λ < 1 and a regressor that stops exciting some
// direction (tool resting still: φ = [0 0 x0]), eq. (17) divides that direction of P by λ every
// step, so P grows as λ^-n without bound and the next informative sample throws the estimate
// away ("covariance wind-up"). Here the division is by λ_eff = clamp(tr(P⁺)/trace_max, λ, 1)
// instead of λ, where P⁺ = P − k φᵀP is the undivided update: forgetting is exactly eq. (17)
// while tr(P) stays below trace_max and is switched off (λ_eff = 1) where it would exceed it. P
// stays symmetric positive definite (it is re-symmetrised every step) and tr(P) <= max(trace_max,
// tr(P0)). The number of steps in which the guard acted is counted in the state.
#include "estimation/mds.hpp"

namespace pcavr::estimation {

struct EwrlsSettings {
  double lambda = 0.98;          // forgetting factor λ, 0 < λ <= 1 (paper 001 eq. 16-17)
  double initial_covariance = 1e3;  // P(0) = p0·I in scaled coordinates
  double trace_max = 1e4;        // wind-up guard: bound on tr(P) in scaled coordinates
  Vec3 initial_theta{0, 0, 0};   // θ(0) = [m b k] (kg, N·s/m, N/m)
  RegressorScale scale;

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("lambda", lambda, "forgetting factor (0, 1]", Range{1e-6, 1.0});
    v("initial_covariance", initial_covariance, "P(0) = p0 I in scaled coordinates", Range{1e-9, 1e12});
    v("trace_max", trace_max, "wind-up guard: bound on trace(P) in scaled coordinates", Range{1e-9, 1e15});
    v("initial_theta", initial_theta, "initial [m b k] (kg, N s/m, N/m)");
    scale.visit(v);
  }
  // Checks settings built in code (YAML loading checks the same ranges); throws InputError naming the key.
  void validate(const char* prefix = "ewrls") const;
};

// Mutable state of one RLS estimator (EWRLS or affRLS), in scaled coordinates.
struct RlsState {
  Vec3 theta_s = Vec3::Zero();   // θ_s = θ .* s
  Mat3 P = Mat3::Identity();     // covariance (scaled coordinates)
  long updates = 0;
  long guard_steps = 0;          // steps in which the wind-up guard limited forgetting
};

RlsState ewrls_init(const EwrlsSettings& s);

// One EWRLS step with forgetting factor `lambda` (affRLS passes its adapted λ): paper 001 eq.
// (15)-(17). Returns the a-priori prediction error Y − θ̂ᵀ(n−1)φ(n) (N). No allocation.
double ewrls_update(const EwrlsSettings& s, double lambda, RlsState& st, const Vec3& phi, double y_N);

// θ̂ = [m b k] in physical units.
inline Vec3 rls_theta(const EwrlsSettings& s, const RlsState& st) { return st.theta_s.cwiseQuotient(s.scale.s); }

// The EWRLS estimator as an object: settings fixed at construction, state updated per sample.
class Ewrls {
 public:
  explicit Ewrls(const EwrlsSettings& s) : s_(s) { s_.validate(); st_ = ewrls_init(s_); }
  double update(const Vec3& phi, double y_N) { return ewrls_update(s_, s_.lambda, st_, phi, y_N); }
  Vec3 theta() const { return rls_theta(s_, st_); }
  const RlsState& state() const { return st_; }
  const EwrlsSettings& settings() const { return s_; }

 private:
  EwrlsSettings s_;
  RlsState st_;
};

}  // namespace pcavr::estimation
