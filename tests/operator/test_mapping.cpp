#include <gtest/gtest.h>

#include "operator/mapping.hpp"

namespace pcavr::op {
namespace {

TEST(Mapping, Equation2MapsDisplacementsScaledAndRotated) {
  MappingSettings s;  // K = 5, device z (towards the operator) -> base -y
  MasterSlaveMapping m(s);
  m.index(Vec3(0.01, 0.0, 0.0), Vec3(0.15, -0.35, 0.10));
  EXPECT_TRUE(m.robot_position_m(Vec3(0.01, 0.0, 0.0)).isApprox(Vec3(0.15, -0.35, 0.10)));
  EXPECT_TRUE(m.robot_position_m(Vec3(0.01, 0.0, 0.02)).isApprox(Vec3(0.15, -0.45, 0.10)));  // towards operator
  EXPECT_TRUE(m.robot_position_m(Vec3(0.01, 0.01, 0.0)).isApprox(Vec3(0.15, -0.35, 0.15)));  // up
  EXPECT_TRUE(m.robot_position_m(Vec3(0.03, 0.0, 0.0)).isApprox(Vec3(0.25, -0.35, 0.10)));   // right
}

TEST(Mapping, InverseRoundTrips) {
  MappingSettings s;
  s.gain = 3.0;
  s.rpy_device_to_base_rad = Vec3(0.3, -0.2, 1.1);
  s.offset_base_m = Vec3(0.01, 0.02, -0.03);
  MasterSlaveMapping m(s);
  m.index(Vec3(0.02, -0.01, 0.005), Vec3(0.1, -0.4, 0.2));
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(0.05, -0.03, 0.02), Vec3(-0.07, 0.05, -0.03)}) {
    EXPECT_LT((m.device_position_m(m.robot_position_m(p)) - p).norm(), 1e-12);
  }
  EXPECT_LT((m.to_device(m.to_base(Vec3(1, 2, 3))) - Vec3(1, 2, 3)).norm(), 1e-12);
}

TEST(Mapping, OrientationIsMappedIncrementally) {
  MasterSlaveMapping m(MappingSettings{});
  const Quat q_robot0(Eigen::AngleAxisd(M_PI, Vec3::UnitX()));
  m.index(Vec3::Zero(), Vec3::Zero(), Quat::Identity(), q_robot0);
  EXPECT_LT(m.robot_orientation(Quat::Identity()).angularDistance(q_robot0), 1e-12);
  // A device rotation about its y (up) axis is a robot rotation about base z.
  const Quat dq(Eigen::AngleAxisd(0.4, Vec3::UnitY()));
  const Quat expected = Quat(Eigen::AngleAxisd(0.4, Vec3::UnitZ())) * q_robot0;
  EXPECT_LT(m.robot_orientation(dq).angularDistance(expected), 1e-12);
}

TEST(Mapping, ClutchingKeepsTheRobotStillAndReindexesWithoutAJump) {
  MasterSlaveMapping m(MappingSettings{});
  m.index(Vec3::Zero(), Vec3(0.1, -0.3, 0.1));
  const Vec3 before = m.robot_position_m(Vec3(0.02, 0, 0));
  m.set_clutch(true, Vec3(0.02, 0, 0));
  EXPECT_EQ(m.robot_position_m(Vec3(-0.05, 0.03, 0.01)), before);  // device moves, robot stays
  m.set_clutch(false, Vec3(-0.05, 0.03, 0.01));
  EXPECT_LT((m.robot_position_m(Vec3(-0.05, 0.03, 0.01)) - before).norm(), 1e-12);
  EXPECT_LT((m.robot_position_m(Vec3(-0.04, 0.03, 0.01)) - (before + Vec3(0.05, 0, 0))).norm(), 1e-12);
}

}  // namespace
}  // namespace pcavr::op
