#include "contact/measurement.hpp"

#include <cmath>
#include <numbers>

namespace pcavr::contact {

LowPass2 LowPass2::butterworth(double cutoff_hz, double sample_hz) {
  // Bilinear transform of H(s) = ω² / (s² + √2 ω s + ω²) with the cutoff pre-warped.
  const double K = std::tan(std::numbers::pi * cutoff_hz / sample_hz);
  const double norm = 1.0 / (1.0 + std::sqrt(2.0) * K + K * K);
  LowPass2 f;
  f.b0 = K * K * norm;
  f.b1 = 2 * f.b0;
  f.b2 = f.b0;
  f.a1 = 2 * (K * K - 1) * norm;
  f.a2 = (1 - std::sqrt(2.0) * K + K * K) * norm;
  return f;
}

void SignalConditioner::reset(double x_m, double f_N) {
  fx_.reset(x_m);
  ff_.reset(f_N);
  xf_.fill(x_m);
  ffh_.fill(f_N);
  n_ = 0;
}

Conditioned SignalConditioner::step(double x_m, double f_N) {
  xf_[2] = xf_[1];
  xf_[1] = xf_[0];
  xf_[0] = fx_.step(lp_, x_m);
  ffh_[1] = ffh_[0];
  ffh_[0] = ff_.step(lp_, f_N);
  ++n_;
  Conditioned c;
  c.valid = n_ >= 3;
  // Central differences at n − 1: ẋ = (x[n] − x[n−2]) / 2T, ẍ = (x[n] − 2x[n−1] + x[n−2]) / T².
  const double xd = (xf_[0] - xf_[2]) / (2 * dt_);
  const double xdd = (xf_[0] - 2 * xf_[1] + xf_[2]) / (dt_ * dt_);
  c.phi = Vec3(xdd, xd, xf_[1]);
  c.f_N = ffh_[1];
  return c;
}

bool OnsetDetector::step(double f_N, double z_tcp_m) {
  const int slot = static_cast<int>(n_ % kHistory);
  z_[slot] = z_tcp_m;
  f_[slot] = f_N;
  ++n_;
  if (detected_) return false;
  above_ = f_N > onset_N_ ? above_ + 1 : 0;
  if (above_ < samples_) return false;
  detected_ = true;
  // Walk back from the first sample of the run above the threshold through the earlier brief
  // touches (bounces), stopping after quiet_samples_ without one, then from the first touch to
  // the last sample before it whose mean force is below touch_N.
  const long oldest = std::max<long>(0, n_ - kHistory);
  // Mean force of the `samples_` samples ending at j (a single sample dips below touch_N by
  // noise well inside the contact; the arm's own vibration in free air reaches about 0.35 N
  // over 5 samples, an impact of a bounce several N).
  const auto mean_at = [&](long j) {
    double s = 0;
    for (int q = 0; q < samples_; ++q) s += f_[static_cast<int>((j - q) % kHistory)];
    return s / samples_;
  };
  const long oldest_window = oldest + samples_;
  long i = n_ - samples_;  // the first sample of the run above onset_N
  for (long j = i - 1, quiet = 0; j > oldest_window && quiet < quiet_samples_; --j) {
    if (mean_at(j) >= onset_N_) {  // an earlier touch of this contact: a bounce
      i = j;
      quiet = 0;
    } else {
      ++quiet;
    }
  }
  --i;
  while (i > oldest_window && mean_at(i) >= touch_N_) --i;
  i = std::max(i, oldest);
  z0_m_ = z_[static_cast<int>(i % kHistory)];
  return true;
}

}  // namespace pcavr::contact
