#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"
#include "sim/arm_settings.hpp"
#include "sim/contact_monitor.hpp"
#include "sim/tracking.hpp"

namespace pcavr::sim {
namespace {

// Seeded random targets in the free space above the obstacles, each at most 0.3 m from the last.
std::vector<Vec3> random_targets(int n, std::uint64_t seed, Vec3 start) {
  Rng rng = make_rng(seed);
  std::uniform_real_distribution<double> ux(-0.35, 0.30), uy(-0.62, -0.25), uz(0.13, 0.25);
  std::vector<Vec3> out;
  Vec3 prev = start;
  while (static_cast<int>(out.size()) < n) {
    const Vec3 p(ux(rng), uy(rng), uz(rng));
    if ((p - prev).norm() > 0.3) continue;
    out.push_back(p);
    prev = p;
  }
  return out;
}

TEST(ArmController, ReachesTwentyRandomTargetsWithin2mmIn2sEachWithinJointLimits) {
  World w = World::load("scenes/workcell.xml");
  const ArmSettings s = load_arm_settings("config/arm.yaml");  // the real LWA 4D limits
  ArmController c(w, s.controller, arm_joint_limits(w, s));
  ContactMonitor cm(w);
  const auto targets = random_targets(20, 42, w.tcp_position_m());
  for (std::size_t k = 0; k < targets.size(); ++k) {
    c.set_target(targets[k]);
    const TrackingStats st = run_tracking(w, c, cm, nullptr, 2.0);
    EXPECT_LT(st.final_error_m, 0.002) << "target " << k << " " << targets[k].transpose();
    EXPECT_LE(st.max_velocity_ratio, 1.0) << "target " << k;
    EXPECT_LE(st.max_limit_excess_rad, 0.0) << "target " << k;
  }
  EXPECT_TRUE(cm.events().empty());
  EXPECT_EQ(c.saturated_count(), 0);
}

TEST(ArmController, OrientationTargetPointsTheProbeDown) {
  World w = World::load("scenes/workcell.xml");
  const ArmSettings s = load_arm_settings("config/arm.yaml");
  ArmController c(w, s.controller, arm_joint_limits(w, s));
  ContactMonitor cm(w);
  const Quat down(Eigen::AngleAxisd(M_PI, Vec3::UnitX()));
  const Quat tilted = down * Quat(Eigen::AngleAxisd(0.3, Vec3::UnitY()));
  c.set_target(Vec3(0.05, -0.40, 0.18), tilted);
  run_tracking(w, c, cm, nullptr, 3.0);
  const Quat now(w.tcp_rotation());
  EXPECT_LT(now.angularDistance(tilted), 0.01);
  EXPECT_LT((w.tcp_position_m() - Vec3(0.05, -0.40, 0.18)).norm(), 0.002);
}

TEST(ArmController, ReferenceStaysInsideThePositionLimitsForAnUnreachableTarget) {
  World w = World::load("scenes/workcell.xml");
  const ArmSettings s = load_arm_settings("config/arm_fast.yaml");
  ArmController c(w, s.controller, arm_joint_limits(w, s));
  ContactMonitor cm(w);
  c.set_target(Vec3(0.0, -2.0, 0.3));  // far out of reach: the arm stretches and stops
  const TrackingStats st = run_tracking(w, c, cm, nullptr, 4.0);
  EXPECT_LE(st.max_limit_excess_rad, 0.0);
  EXPECT_LE(st.max_velocity_ratio, 1.0);
  for (int i = 0; i < kArmDof; ++i) EXPECT_TRUE(std::isfinite(w.arm_q_rad()[i]));
}

}  // namespace
}  // namespace pcavr::sim
