#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "sim/arm_model.hpp"
#include "sim/world.hpp"

namespace pcavr::sim {
namespace {

TEST(ArmModel, UrdfHasSevenRevoluteJointsWithTheirLimitsAndTheToolFrame) {
  const ArmSpec arm = load_arm_urdf("models/lwa4d.urdf");
  ASSERT_EQ(arm.joints.size(), 7u);
  const double upper[7] = {3.1216, 2.12, 3.1216, 2.16, 3.1216, 2.07, 2.94};
  const double vel[7] = {0.43633, 0.43633, 0.4189, 0.4189, 0.43633, 1.2566, 1.2566};
  const double effort[7] = {216, 216, 81.5, 81.5, 20.7, 15, 15};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(arm.joints[i].name, "arm_" + std::to_string(i + 1) + "_joint");
    EXPECT_DOUBLE_EQ(arm.joints[i].upper_rad, upper[i]);
    EXPECT_DOUBLE_EQ(arm.joints[i].lower_rad, -upper[i]);
    EXPECT_DOUBLE_EQ(arm.joints[i].velocity_rad_per_s, vel[i]);
    EXPECT_DOUBLE_EQ(arm.joints[i].effort_Nm, effort[i]);
  }
  EXPECT_EQ(arm.tool_link, "tcp_link");
  EXPECT_DOUBLE_EQ(arm.tool_radius_m, 0.010);
}

TEST(ArmModel, ZeroPoseMatchesThePublishedAxisHeights) {
  // Published LWA 4D kinematics: axes meet at 0.38, 0.708, 1.031 m; flange at 1.1134 m. Our tool centre
  // point is 0.143 m beyond the flange (33 mm sensor + 110 mm probe).
  const ArmSpec arm = load_arm_urdf("models/lwa4d.urdf");
  const Iso3 tcp = forward_kinematics(arm, VecX::Zero(7));
  EXPECT_NEAR(tcp.translation().x(), 0.0, 1e-9);
  EXPECT_NEAR(tcp.translation().y(), 0.0, 1e-9);
  EXPECT_NEAR(tcp.translation().z(), 1.1134 + 0.143, 1e-9);
}

TEST(ArmModel, UrdfKinematicsAgreeWithTheMujocoSceneAtRandomPoses) {
  const ArmSpec arm = load_arm_urdf("models/lwa4d.urdf");
  World world = World::load("scenes/workcell.xml");
  Rng rng = make_rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    VecX q(7);
    for (int i = 0; i < 7; ++i) {
      const double u = unit(rng);
      q[i] = arm.joints[i].lower_rad + u * (arm.joints[i].upper_rad - arm.joints[i].lower_rad);
    }
    world.set_arm_q(q);
    const Iso3 fk = forward_kinematics(arm, q);
    EXPECT_LT((fk.translation() - world.tcp_position_m()).norm(), 1e-9);
    EXPECT_LT((fk.linear() - world.tcp_rotation()).norm(), 1e-9);
  }
}

TEST(ArmModel, MissingOrMalformedUrdfIsAnInputErrorNamingTheFile) {
  EXPECT_THROW(load_arm_urdf("models/none.urdf"), InputError);
  try {
    load_arm_urdf("tests/sim/data/malformed.urdf");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("malformed.urdf"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pcavr::sim
