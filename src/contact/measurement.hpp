#pragma once
// The slave side's measurements as a real system has them, and their conditioning (no MuJoCo
// here: plain signal processing on 1 kHz samples).
//
// - Displacement x from the joint encoders: each joint angle quantised to 2π/counts, then forward
//   kinematics of the tool centre point (contact/contact_cell.hpp), x = z0 − z_tcp (m, positive
//   into the plate) with z0 the tool height at contact onset.
// - Force from the wrist F/T sensor: the gravity-compensated contact force on the probe
//   (sim::wrist_contact_force_base_N), its z component, plus white Gaussian noise σ and
//   quantisation to the sensor's resolution.
// - Conditioning: x and f go through the SAME 2nd-order Butterworth low-pass H (bilinear
//   transform, cutoff fc). Because the MDS model is linear and time-invariant, H(f) = m·H(ẍ) +
//   b·H(ẋ) + k·H(x) holds exactly, so the filter's lag does not bias the estimate (a
//   state-variable-filter argument); ẋ and ẍ are central differences of the filtered x at the
//   previous sample, aligned with the filtered x and f of that sample (one sample of delay, errors
//   O((ωT)²) ≈ 0.05 % at 3.7 Hz). Encoder quantisation of ~5 µm would give ~5 m/s² of
//   second-difference noise unfiltered; after the filter it is a few mm/s².
#include <array>

#include "core/math.hpp"

namespace pcavr::contact {

// Rounds v to the nearest multiple of step (step <= 0: unchanged).
inline double quantise(double v, double step) { return step > 0 ? step * std::round(v / step) : v; }

// 2nd-order Butterworth low-pass, direct form I (coefficients fixed at construction).
struct LowPass2 {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
  static LowPass2 butterworth(double cutoff_hz, double sample_hz);
};

struct LowPass2State {
  double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
  void reset(double value) { x1 = x2 = y1 = y2 = value; }  // steady state at `value`
  double step(const LowPass2& f, double x) {
    const double y = f.b0 * x + f.b1 * x1 + f.b2 * x2 - f.a1 * y1 - f.a2 * y2;
    x2 = x1; x1 = x; y2 = y1; y1 = y;
    return y;
  }
};

// One conditioned sample: φ = [ẍ ẋ x] and f, both filtered, at time t − T (one sample delay).
struct Conditioned {
  Vec3 phi = Vec3::Zero();
  double f_N = 0;
  bool valid = false;  // false until three filtered samples exist
};

class SignalConditioner {
 public:
  SignalConditioner(double cutoff_hz, double sample_hz) : lp_(LowPass2::butterworth(cutoff_hz, sample_hz)), dt_(1.0 / sample_hz) {}
  void reset(double x_m, double f_N);
  // Feeds raw x (m) and f (N) of sample n; returns the conditioned sample n − 1.
  Conditioned step(double x_m, double f_N);
  // The same filter for a reference signal (used on the true force, so errors compare like with like).
  const LowPass2& filter() const { return lp_; }

 private:
  LowPass2 lp_;
  double dt_;
  LowPass2State fx_, ff_;
  std::array<double, 3> xf_{};  // filtered x at n, n−1, n−2
  std::array<double, 2> ffh_{}; // filtered f at n, n−1
  int n_ = 0;
};

// Contact onset from the force: f > onset_N for `samples` consecutive samples. The displacement
// reference is the tool height where the tool had just not yet touched, from a ring buffer of the
// last kHistory samples: walking back from the onset through the brief touches before it (a
// mean force over `samples` samples reaching onset_N without lasting: a bounce) until
// `quiet_samples` samples pass without one, then from the first of them to the last sample
// whose mean force over the `samples` samples ending there is below touch_N. A tool that
// bounces on the object (touches, flies off for some ms while the object is still pressed in,
// touches again) so keeps the height of its first touch, not that of its last flight, which lies
// inside the object by as much as the bounces pressed it in (measured on the press task's
// 300 N/m plate: 3.8 mm, k̂ 2.5 times the truth). That reference lies at most about
// (touch_N + b·v + 2σ_f)/k inside the object (v: speed at the first touch, σ_f: force noise).
// A linear fit of f against z over the onset samples was tried and was worse (the plate
// accelerates there).
class OnsetDetector {
 public:
  static constexpr int kHistory = 1024;
  OnsetDetector(double onset_N, int samples, double touch_N, int quiet_samples)
      : onset_N_(onset_N), samples_(samples), touch_N_(touch_N), quiet_samples_(quiet_samples) {}
  // Returns true on the sample contact is detected (once).
  bool step(double f_N, double z_tcp_m);
  bool in_contact() const { return detected_; }
  double z0_m() const { return z0_m_; }

 private:
  double onset_N_;
  int samples_;
  double touch_N_;
  int quiet_samples_;
  std::array<double, kHistory> z_{}, f_{};
  long n_ = 0;
  int above_ = 0;
  bool detected_ = false;
  double z0_m_ = 0;
};

}  // namespace pcavr::contact
