#pragma once
// Block-wise sliding least squares (BSLS) on the MDS model: the least-squares θ over the last N
// samples, the baseline of paper 001 section 4 (its ref. 3).
//
//   θ̂(n) = argmin_θ Σ_{i=n−N+1..n} (Y(i) − θᵀφ(i))²  =  (Σ φφᵀ)⁻¹ Σ φY   (normal equations)
//
// The window is a ring buffer allocated once. Every `solve_every` samples the normal equations
// are rebuilt from the whole window (O(N) per solve, no running sums that drift) and solved
// (3×3 LDLᵀ, fixed size, no allocation), so the cost per sample grows linearly with N.
//
// Poor-excitation guard: the normal matrix (scaled coordinates) gets a small ridge δ·N·I, and if
// its reciprocal condition number (min/max eigenvalue) is below `min_rcond` the previous estimate
// is kept (counted in `held_solves`) instead of solving a near-singular system.
#include <vector>

#include "estimation/mds.hpp"

namespace pcavr::estimation {

struct BslsSettings {
  int window = 100;            // N samples
  int solve_every = 1;         // re-solve every this many samples (1 = sliding by one sample)
  double ridge = 1e-9;         // δ: ridge δ·N·I added to the scaled normal matrix
  double min_rcond = 1e-8;     // hold the estimate when λmin/λmax of the normal matrix is below this
  Vec3 initial_theta{0, 0, 0}; // estimate before the first solve (kg, N s/m, N/m)
  RegressorScale scale;

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("window", window, "N samples in the sliding window", Range{3, 1e7});
    v("solve_every", solve_every, "re-solve every this many samples", Range{1, 1e7});
    v("ridge", ridge, "ridge added to the normal matrix, per sample (scaled coordinates)", Range{0.0, 1e6});
    v("min_rcond", min_rcond, "hold the estimate below this reciprocal condition number", Range{0.0, 1.0});
    v("initial_theta", initial_theta, "estimate before the first solve [m b k]");
    scale.visit(v);
  }
  void validate(const char* prefix = "bsls") const;
};

struct BslsState {
  std::vector<Vec3> phi_s;     // ring buffer of scaled regressors (size N, allocated once)
  std::vector<double> y_N;     // ring buffer of outputs
  int head = 0;                // next slot to write
  int count = 0;               // samples in the window (<= N)
  long samples = 0;
  Vec3 theta_s = Vec3::Zero();
  long held_solves = 0;        // solves skipped by the poor-excitation guard
};

BslsState bsls_init(const BslsSettings& s);

// Adds one sample and (every solve_every samples, once the window holds 3 or more) re-solves.
// Returns the a-priori prediction error (N). No allocation.
double bsls_update(const BslsSettings& s, BslsState& st, const Vec3& phi, double y_N);

inline Vec3 bsls_theta(const BslsSettings& s, const BslsState& st) { return st.theta_s.cwiseQuotient(s.scale.s); }

class Bsls {
 public:
  explicit Bsls(const BslsSettings& s) : s_(s) { s_.validate(); st_ = bsls_init(s_); }
  double update(const Vec3& phi, double y_N) { return bsls_update(s_, st_, phi, y_N); }
  Vec3 theta() const { return bsls_theta(s_, st_); }
  const BslsState& state() const { return st_; }
  const BslsSettings& settings() const { return s_; }

 private:
  BslsSettings s_;
  BslsState st_;
};

}  // namespace pcavr::estimation
