#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include "haptics/device.hpp"

namespace pcavr::haptics {
namespace {

TEST(Device, TheOutputIsNotLimitedHereTheDeviceModelLimitsIt) {
  DeviceSettings s;
  s.smoothing = false;
  DeviceState st;
  const Vec3 f = device_output(s, st, Vec3(10, 0, 0), Vec3(0, 2, 0), 0.001);
  EXPECT_EQ(f, Vec3(10, 2, 0));  // op::renderable_force applies the peak and continuous ratings
}

TEST(Device, NonFiniteInputGivesZeroNotNaN) {
  DeviceSettings s;
  DeviceState st;
  const Vec3 f = device_output(s, st, Vec3(std::nan(""), 0, 0), Vec3(0, INFINITY, 0), 0.001);
  EXPECT_EQ(f, Vec3::Zero());
  EXPECT_EQ(st.non_finite, 1u);
}

TEST(Device, SmoothingDelaysGuidanceButPassesTheRegionalForceAtOnce) {
  DeviceSettings s;
  DeviceState st;
  device_output(s, st, Vec3::Zero(), Vec3::Zero(), 0.001);
  const Vec3 step = device_output(s, st, Vec3(0, 0, 1.0), Vec3(0.5, 0, 0), 0.001);
  EXPECT_DOUBLE_EQ(step.z(), 1.0);          // regional: undelayed
  EXPECT_LT(step.x(), 0.5 * 0.06);          // guidance: first-order lag, tau = 20 ms
  EXPECT_LE(step.x(), s.guidance_rate_limit_N_per_s * 0.001 + 1e-12);  // and rate-limited
  Vec3 f;
  for (int k = 0; k < 300; ++k) f = device_output(s, st, Vec3(0, 0, 1.0), Vec3(0.5, 0, 0), 0.001);
  EXPECT_NEAR(f.x(), 0.5, 1e-4);            // settles to the guidance force
  s.smoothing = false;
  DeviceState raw;
  EXPECT_DOUBLE_EQ(device_output(s, raw, Vec3::Zero(), Vec3(0.5, 0, 0), 0.001).x(), 0.5);
}

TEST(Device, ClampNormKeepsDirection) {
  EXPECT_EQ(clamp_norm(Vec3(3, 4, 0), 10), Vec3(3, 4, 0));
  EXPECT_TRUE(clamp_norm(Vec3(3, 4, 0), 1).isApprox(Vec3(0.6, 0.8, 0)));
  EXPECT_EQ(clamp_norm(Vec3::Zero(), 0), Vec3::Zero());
}

}  // namespace
}  // namespace pcavr::haptics
