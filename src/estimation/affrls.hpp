#pragma once
// Adaptive forgetting factor RLS (affRLS), paper 001 eq. (18) and its algorithm listing:
//
//   1: θ_c = EWRLS(Y, X, λ)                         (eq. 15-17, one step with the current λ)
//   2-4: e(i) = Y(i) − θ_cᵀφ(i),  k−L+1 <= i <= k   (eq. 18, window of the last L samples)
//   5: E = eᵀe / L
//   6-12: if E > β: λ = 0.9;  else if λ < 0.98: λ = λ + 0.08/L;  else λ = 0.98
//   with β = (4–6)·Var{e(k)}.
//
// How Var{e(k)} is estimated (the paper does not say): it is the variance of the window prediction
// error in the stationary regime, i.e. the noise level of e. We track it as a slow exponential
// average of E with time constant `variance_samples` updates,
//     V ← V + (min(E, β) − V) / variance_samples,
// where E enters clipped at the current β, so that a burst after an abrupt change raises V by at
// most a few per cent (and detection stays sensitive), while a persistent model mismatch is
// absorbed within a few time constants instead of locking λ at 0.9. V starts at, and never falls
// below, `variance_floor_N2` (the force sensor's noise variance: the smallest E an exact model
// can reach). λ starts at lambda_reset, since the first contact is itself a change.
//
// The EWRLS core carries the bounded-trace wind-up guard (estimation/ewrls.hpp).
#include <vector>

#include "estimation/ewrls.hpp"

namespace pcavr::estimation {

struct AffrlsSettings {
  EwrlsSettings rls;             // λ here is unused: affRLS adapts its own
  int window = 10;               // L, the neighbour window of eq. (18), >= 2
  double beta_factor = 5.0;      // β = beta_factor·Var{e}, paper 001: 4–6
  double lambda_reset = 0.9;     // λ after a detected change (paper 001 algorithm line 7)
  double lambda_max = 0.98;      // λ ceiling (line 8-10); raised by (lambda_max − lambda_reset)/L per step
  double variance_floor_N2 = 0.0025;  // floor and start of Var{e} (N²): the force noise variance
  double variance_samples = 200; // time constant of the Var{e} average (updates)

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("rls", rls, "the EWRLS core (its lambda is ignored)");
    v("window", window, "L, window of the prediction error (eq. 18), samples", Range{2, 1e6});
    v("beta_factor", beta_factor, "beta = factor * Var(e); the paper uses 4-6", Range{1.0, 100.0});
    v("lambda_reset", lambda_reset, "forgetting factor after a detected change", Range{1e-6, 1.0});
    v("lambda_max", lambda_max, "forgetting factor ceiling", Range{1e-6, 1.0});
    v("variance_floor_N2", variance_floor_N2, "floor and start of Var(e) (N^2)", Range{1e-30, 1e6});
    v("variance_samples", variance_samples, "time constant of the Var(e) average (updates)", Range{1.0, 1e9});
  }
  void validate(const char* prefix = "affrls") const;
};

struct AffrlsState {
  RlsState rls;
  double lambda = 0.9;
  double E_N2 = 0;               // last window mean-square error (N²)
  double var_e_N2 = 0;           // Var{e} estimate (N²)
  double beta_N2 = 0;            // last threshold (N²)
  bool detected = false;         // E > β at the last update
  long detections = 0;           // updates with E > β
  long change_events = 0;        // rising edges of `detected`
  std::vector<Vec3> phi_s;       // ring buffer of the last L scaled regressors (allocated once)
  std::vector<double> y_N;
  int head = 0, count = 0;
};

AffrlsState affrls_init(const AffrlsSettings& s);

// One affRLS step (paper 001 algorithm). Returns the a-priori prediction error (N). No allocation.
double affrls_update(const AffrlsSettings& s, AffrlsState& st, const Vec3& phi, double y_N);

class Affrls {
 public:
  explicit Affrls(const AffrlsSettings& s) : s_(s) { s_.validate(); st_ = affrls_init(s_); }
  double update(const Vec3& phi, double y_N) { return affrls_update(s_, st_, phi, y_N); }
  Vec3 theta() const { return rls_theta(s_.rls, st_.rls); }
  const AffrlsState& state() const { return st_; }
  const AffrlsSettings& settings() const { return s_; }

 private:
  AffrlsSettings s_;
  AffrlsState st_;
};

}  // namespace pcavr::estimation
