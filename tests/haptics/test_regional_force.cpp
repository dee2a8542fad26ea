// The regional force of eq. (17) (paper 000) in the tick: the damping acts on a low-passed HIP
// velocity, and the slide lift pulls no force.
#include <gtest/gtest.h>

#include <algorithm>

#include "haptics/engine.hpp"
#include "haptics/procedural_cloud.hpp"

namespace pcavr::haptics {
namespace {

HapticsSettings regional_only() {
  HapticsSettings s;
  s.guidance.method = GuidanceMethod::kNone;
  return s;
}

// Rests 2 mm deep on the plane z = 0, then steps the HIP one encoder count (0.275 mm in robot
// space: 0.055 mm x mapping gain 5) further in; returns the largest tick-to-tick force change.
double count_step_jump_N(const HapticsSettings& s) {
  ConstraintModel model(s);
  model.update_cloud(testing::plane_cloud(0.0025, 0.1));
  ConstraintState st;
  TickOutput out;
  const double rc = s.regional.tool_radius_m + s.regional.clearance_m;
  for (int k = 0; k < 300; ++k) tick(model, st, Vec3(0, 0, std::max(rc - 0.002, 0.03 - 0.0001 * k)), out);
  Vec3 prev = out.f_regional_N;
  double jump = 0;
  for (int k = 0; k < 100; ++k) {
    tick(model, st, Vec3(0, 0, rc - 0.002 - 0.000275), out);
    jump = std::max(jump, (out.f_regional_N - prev).norm());
    prev = out.f_regional_N;
  }
  return jump;
}

TEST(RegionalForce, OneEncoderCountGivesNoOneTickDampingSpike) {
  HapticsSettings s = regional_only();
  const double spring_N = s.regional.stiffness_N_per_m * 0.000275;
  // One-tick difference (the papers' V_HIP): B * 0.275 m/s = 0.55 N of damping for one tick.
  s.regional.velocity_time_constant_s = 0.0;
  EXPECT_NEAR(count_step_jump_N(s), spring_N + s.regional.damping_N_s_per_m * 0.275, 1e-3);
  // Low-passed (tau = 10 ms): B * 0.275 mm / tau at most, 0.055 N.
  s.regional.velocity_time_constant_s = 0.01;
  EXPECT_LE(count_step_jump_N(s), spring_N + s.regional.damping_N_s_per_m * 0.000275 / 0.01 + 1e-6);
}

TEST(RegionalForce, AHipCrossingTheSurfaceFeelsNoStepOfTheSlideLift) {
  const HapticsSettings s = regional_only();
  ConstraintModel model(s);
  model.update_cloud(testing::plane_cloud(0.0025, 0.1));
  ConstraintState st;
  TickOutput out;
  const double rc = s.regional.tool_radius_m + s.regional.clearance_m;
  // 1 um per tick (1 mm/s) from 0.5 mm above the isosurface to 0.5 mm below it.
  Vec3 prev = Vec3::Zero();
  double jump = 0;
  for (int k = 0; k <= 1000; ++k) {
    tick(model, st, Vec3(0, 0, rc + 0.0005 - 1e-6 * k), out);
    if (k > 0) jump = std::max(jump, (out.f_regional_N - prev).norm());
    prev = out.f_regional_N;
  }
  EXPECT_TRUE(out.in_contact);
  EXPECT_NEAR(out.f_regional_N.z(), s.regional.stiffness_N_per_m * 0.0005, 0.01);
  // K * 1 um of spring and B * 1 mm/s of damping per tick, not K * slide_lift_m (0.16 N).
  EXPECT_LT(jump, 0.01);
}

// A plane sampled at 2.5 mm with 1 mm of normal noise, at the scenarios' K = 200 N/m and RR = 3 mm.
struct NoisyPlane {
  HapticsSettings s = regional_only();
  cloud::PointCloud cloud = testing::plane_cloud(0.0025, 0.15);
  NoisyPlane() {
    s.regional.stiffness_N_per_m = 200.0;
    s.regional.clearance_m = 0.003;
    testing::add_noise(cloud, 0.001, 7);
  }
  double rest_z_m() const { return s.regional.tool_radius_m + s.regional.clearance_m - 0.003; }
};

// The held contact planes make a still HIP a fixed point: the proxy does not alternate between
// the planes of two noisy points, and the force is constant to micronewtons.
TEST(RegionalForce, AStillHipOnANoisyPlaneGivesAConstantForce) {
  const NoisyPlane np;
  ConstraintModel model(np.s);
  model.update_cloud(np.cloud);
  ConstraintState st;
  TickOutput out;
  for (int k = 0; k < 500; ++k) tick(model, st, Vec3(0.01, 0.02, std::max(np.rest_z_m(), 0.03 - 0.00005 * k)), out);
  const Vec3 proxy = out.proxy_m, f = out.f_regional_N;
  for (int k = 0; k < 500; ++k) {
    tick(model, st, Vec3(0.01, 0.02, np.rest_z_m()), out);
    EXPECT_EQ(out.proxy_m, proxy);
    EXPECT_LT((out.f_regional_N - f).norm(), 1e-4);  // eq. (18)'s query point settles (uN)
  }
  EXPECT_TRUE(out.in_contact);
  EXPECT_GT(f.norm(), 0.3);
}

// Sliding at 5 cm/s over the noisy plane: the proxy does not stick (it keeps up with the HIP) and
// the force, anchored on the implicit surface (eq. 18), has no tick-to-tick jump over 0.1 N.
TEST(RegionalForce, SlidingOnANoisyPlaneNeitherSticksNorJumps) {
  const NoisyPlane np;
  ConstraintModel model(np.s);
  model.update_cloud(np.cloud);
  ConstraintState st;
  TickOutput out;
  for (int k = 0; k < 500; ++k) tick(model, st, Vec3(-0.05, 0.0, std::max(np.rest_z_m(), 0.03 - 0.00005 * k)), out);
  Vec3 prev = out.f_regional_N;
  double jump = 0, lag = 0;
  for (int k = 1; k <= 2000; ++k) {  // 10 cm
    const Vec3 hip(-0.05 + 0.00005 * k, 0.0, np.rest_z_m());
    tick(model, st, hip, out);
    jump = std::max(jump, (out.f_regional_N - prev).norm());
    lag = std::max(lag, (out.proxy_m - hip).head<2>().norm());
    prev = out.f_regional_N;
    ASSERT_TRUE(out.in_contact) << k;
  }
  EXPECT_LT(lag, 0.003);
  EXPECT_LE(jump, 0.1);
}

}  // namespace
}  // namespace pcavr::haptics
