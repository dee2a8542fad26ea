// Constraints stage on an analytic surface: a plane of points at z = 0 (base frame).
#include <gtest/gtest.h>

#include "teleop/constraints.hpp"

namespace pcavr::teleop {
namespace {

SceneCloud plane_cloud() {
  SceneCloud c;
  for (int i = -60; i <= 60; ++i)
    for (int j = -60; j <= 60; ++j) c.cloud.p_m.emplace_back(0.002f * i, 0.002f * j, 0.0f);
  return c;
}

TEST(ConstraintsStep, EnvironmentIPassesTheHipThrough) {
  Scenario sc = load_scenario("config/scenarios/paper000_T1_env1.yaml");
  const ConstraintsModel model = make_constraints_model(sc);
  EXPECT_FALSE(model.enabled);
  ConstraintsState s = make_constraints_state(sc, plane_cloud(), true);
  const haptics::TickOutput out = constraints_step(model, s, Vec3(0, 0, -0.05));
  EXPECT_EQ(out.proxy_m, Vec3(0, 0, -0.05));
  EXPECT_EQ(out.f_device_N, Vec3::Zero());
}

TEST(ConstraintsStep, AHipPressedIntoThePlaneLeavesTheProxyOnItAndPushesBack) {
  Scenario sc = load_scenario("config/scenarios/paper000_T1_env2.yaml", {"constraints.method=none"});
  const ConstraintsModel model = make_constraints_model(sc);
  ConstraintsState s = make_constraints_state(sc, plane_cloud(), true);
  const auto& R = sc.haptics.regional;
  haptics::TickOutput out;
  for (int k = 0; k <= 400; ++k) out = constraints_step(model, s, Vec3(0, 0, std::max(-0.002, 0.03 - 0.0001 * k)));
  for (int k = 0; k < 200; ++k) out = constraints_step(model, s, Vec3(0, 0, -0.002));  // at rest
  EXPECT_TRUE(out.in_contact);
  // The proxy rests on the isosurface tool_radius + clearance above the points.
  EXPECT_NEAR(out.proxy_m.z(), R.tool_radius_m + R.clearance_m, 1e-3);
  EXPECT_NEAR(out.proxy_m.head<2>().norm(), 0.0, 1e-9);
  // Paper 000 eq. 17 at rest: K (proxy - HIP), the proxy taken on the plane below the slide lift.
  EXPECT_NEAR(out.f_regional_N.z(), R.stiffness_N_per_m * (out.proxy_m.z() - R.slide_lift_m + 0.002), 1e-6);
  EXPECT_EQ(out.f_device_N, out.f_regional_N);  // no guidance; the device model limits it
}

TEST(ConstraintsStep, ANewCloudIsWhatTheNextTickSees) {
  Scenario sc = load_scenario("config/scenarios/paper000_T1_env2.yaml", {"constraints.method=none"});
  const ConstraintsModel model = make_constraints_model(sc);
  ConstraintsState s = make_constraints_state(sc, SceneCloud{}, true);
  EXPECT_FALSE(constraints_step(model, s, Vec3(0, 0, 0.005)).in_contact);  // nothing there yet
  update_constraints(s, plane_cloud());
  const haptics::TickOutput out = constraints_step(model, s, Vec3(0, 0, 0.005));
  EXPECT_TRUE(out.in_contact);  // the plane moved into the resting tool: pushed out
  EXPECT_GT(out.proxy_m.z(), 0.005);
}

}  // namespace
}  // namespace pcavr::teleop
