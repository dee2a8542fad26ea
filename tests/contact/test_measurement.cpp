#include "contact/measurement.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/rng.hpp"

namespace pcavr::contact {
namespace {

constexpr double kPi = std::numbers::pi;

// Steady-state gain of the filter at frequency f, measured by running a sine through it.
double measured_gain(const LowPass2& lp, double f_hz) {
  LowPass2State st;
  double peak = 0;
  for (int n = 0; n < 20000; ++n) {
    const double y = st.step(lp, std::sin(2 * kPi * f_hz * n / 1000.0));
    if (n > 10000) peak = std::max(peak, std::abs(y));
  }
  return peak;
}

TEST(LowPass2, ButterworthHasUnitDcGainAndMinus3dBAtCutoff) {
  const LowPass2 lp = LowPass2::butterworth(20.0, 1000.0);
  EXPECT_NEAR((lp.b0 + lp.b1 + lp.b2) / (1 + lp.a1 + lp.a2), 1.0, 1e-12);
  EXPECT_NEAR(measured_gain(lp, 20.0), 1 / std::sqrt(2.0), 2e-3);
  EXPECT_NEAR(measured_gain(lp, 2.0), 1.0, 1e-3);
}

TEST(SignalConditioner, FilteredForceEqualsMdsOfFilteredRegressor) {
  // The LTI argument of contact/measurement.hpp: filtering f and x with the same H keeps
  // f = θᵀφ up to the central differences' O((ωT)²) error.
  const double m = 1.1, b = 10, k = 300;
  SignalConditioner cond(20.0, 1000.0);
  const auto x_at = [](double t) { return 0.01 + 0.004 * std::sin(2 * kPi * 0.7 * t) + 0.001 * std::sin(2 * kPi * 3.7 * t + 2); };
  const auto xd_at = [](double t) { return 0.004 * 2 * kPi * 0.7 * std::cos(2 * kPi * 0.7 * t) + 0.001 * 2 * kPi * 3.7 * std::cos(2 * kPi * 3.7 * t + 2); };
  const auto xdd_at = [](double t) {
    return -0.004 * std::pow(2 * kPi * 0.7, 2) * std::sin(2 * kPi * 0.7 * t) - 0.001 * std::pow(2 * kPi * 3.7, 2) * std::sin(2 * kPi * 3.7 * t + 2);
  };
  cond.reset(x_at(0), m * xdd_at(0) + b * xd_at(0) + k * x_at(0));
  double max_err = 0, max_f = 0;
  for (int n = 0; n < 5000; ++n) {
    const double t = n / 1000.0;
    const Conditioned c = cond.step(x_at(t), m * xdd_at(t) + b * xd_at(t) + k * x_at(t));
    if (n < 1000) continue;  // start-up transient of the filter
    max_err = std::max(max_err, std::abs(c.f_N - (m * c.phi[0] + b * c.phi[1] + k * c.phi[2])));
    max_f = std::max(max_f, std::abs(c.f_N));
  }
  EXPECT_LT(max_err, 2e-3 * max_f) << "max error " << max_err << " N of " << max_f << " N";
}

TEST(SignalConditioner, FilterTamesEncoderQuantisationInTheAcceleration) {
  // 5 µm quantisation steps of a slow ramp: raw second differences reach 5 m/s², filtered ones not.
  SignalConditioner cond(20.0, 1000.0);
  cond.reset(0, 0);
  double max_xdd = 0;
  for (int n = 0; n < 3000; ++n) {
    const double x = quantise(0.001 * n / 1000.0, 5e-6);  // 1 mm/s ramp, 5 µm steps
    const Conditioned c = cond.step(x, 0);
    if (n > 500) max_xdd = std::max(max_xdd, std::abs(c.phi[0]));
  }
  EXPECT_LT(max_xdd, 0.5);
}

TEST(OnsetDetector, FindsContactAndReferencesDisplacementToTheTouchHeight) {
  // Tool descending at 3 mm/s onto a 300 N/m spring touching at z = 0.08 m, force noise 0.05 N.
  OnsetDetector od(1.0, 5, 0.2, 300);
  Rng rng = make_rng(3);
  std::normal_distribution<double> g(0, 0.05);
  long detected_at = -1;
  for (long n = 0; n < 5000 && detected_at < 0; ++n) {
    const double z = 0.085 - 0.003 * n / 1000.0;
    const double f = 300 * std::max(0.0, 0.08 - z) + g(rng);
    if (od.step(f, z)) detected_at = n;
  }
  ASSERT_GE(detected_at, 0);
  EXPECT_TRUE(od.in_contact());
  // Force reaches 1 N at 3.33 mm inside, i.e. 1.11 s after touching (t = 1.667 s).
  EXPECT_NEAR(detected_at / 1000.0, 1.667 + 1.111, 0.05);
  // Below the touch height by about (touch_N + 2σ)/k at most (noise makes the walk-back stop early).
  EXPECT_LE(od.z0_m(), 0.08 + 1e-5);
  EXPECT_GT(od.z0_m(), 0.08 - (0.2 + 2 * 0.05) / 300);
}

// A tool that bounces: an impact on the plate at rest (z = 0.08 m, 300 N/m; 3 samples of up to
// 8 N, too short for an onset), 40 ms of flight 3.5-4 mm below the touch height while the plate is
// still pressed in, then the press. The reference is the impact's height, not the last flight's.
TEST(OnsetDetector, ABouncingToolKeepsTheHeightOfItsFirstTouch) {
  OnsetDetector od(1.0, 5, 0.2, 300);
  Rng rng = make_rng(5);
  std::normal_distribution<double> g(0, 0.05);
  for (int n = 0; n < 500; ++n) ASSERT_FALSE(od.step(g(rng), 0.085 - 0.00001 * n));  // down to 0.08 m
  for (double f : {8.0, 3.0, 1.5}) ASSERT_FALSE(od.step(f + g(rng), 0.08));
  for (int n = 0; n < 40; ++n) ASSERT_FALSE(od.step(g(rng), 0.0765 - 0.0000125 * n));  // flight above the pressed-in plate
  bool detected = false;
  for (int n = 0; n < 200 && !detected; ++n) {
    const double z = 0.076 - 0.00001 * n;
    detected = od.step(300 * (0.08 - z) + g(rng), z);
  }
  ASSERT_TRUE(detected);
  EXPECT_LE(od.z0_m(), 0.08 + 2e-5);
  EXPECT_GT(od.z0_m(), 0.08 - (0.2 + 2 * 0.05) / 300);  // the flight's 0.0760-0.0765 m would fail this
}

// A touch that ended more than quiet_samples before is another contact: the reference is the
// height where the current one began.
TEST(OnsetDetector, AnEarlierContactAfterAQuietSpellIsNotTheReference) {
  OnsetDetector od(1.0, 5, 0.2, 300);
  Rng rng = make_rng(6);
  std::normal_distribution<double> g(0, 0.05);
  for (int n = 0; n < 100; ++n) ASSERT_FALSE(od.step(g(rng), 0.1));
  for (int n = 0; n < 3; ++n) ASSERT_FALSE(od.step(2.0 + g(rng), 0.09));  // an impact on something at 0.09 m
  for (int n = 0; n < 400; ++n) ASSERT_FALSE(od.step(g(rng), 0.085));      // 0.4 s without a touch
  bool detected = false;
  for (long n = 0; n < 5000 && !detected; ++n) {
    const double z = 0.081 - 0.003 * n / 1000.0;
    detected = od.step(300 * std::max(0.0, 0.08 - z) + g(rng), z);
  }
  ASSERT_TRUE(detected);
  EXPECT_LE(od.z0_m(), 0.08 + 1e-5);
  EXPECT_GT(od.z0_m(), 0.08 - (0.2 + 2 * 0.05) / 300);
}

TEST(OnsetDetector, NoiseAloneDoesNotTriggerOnset) {
  OnsetDetector od(1.0, 5, 0.2, 300);
  Rng rng = make_rng(4);
  std::normal_distribution<double> g(0, 0.2);  // 5 sigma threshold
  for (int n = 0; n < 20000; ++n) EXPECT_FALSE(od.step(g(rng), 0.1));
}

}  // namespace
}  // namespace pcavr::contact
