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

}  // namespace
}  // namespace pcavr::haptics
