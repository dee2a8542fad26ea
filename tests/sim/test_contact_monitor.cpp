#include <gtest/gtest.h>

#include "sim/arm_settings.hpp"
#include "sim/contact_monitor.hpp"
#include "sim/ft_sensor.hpp"
#include "sim/tracking.hpp"

namespace pcavr::sim {
namespace {

struct Rig {
  World w = World::load("scenes/workcell.xml");
  ArmSettings s = load_arm_settings("config/arm.yaml");
  ArmController c{w, s.controller, arm_joint_limits(w, s)};
  ContactMonitor cm{w};
};

TEST(ContactMonitor, DrivingTheToolThroughAnObstacleGivesExactlyOneEventWithPenetration) {
  Rig r;
  // Above the red box (top at z = 0.06), straight down through it, then back up and away.
  ToolPath p;
  p.t_s = {0.0, 2.0, 3.5, 5.0, 6.5};
  p.p_base_m = {r.w.tcp_position_m(), Vec3(0.06, -0.44, 0.15), Vec3(0.06, -0.44, 0.0), Vec3(0.06, -0.44, 0.15),
                Vec3(0.15, -0.35, 0.12)};
  run_tracking(r.w, r.c, r.cm, &p, 7.5);
  ASSERT_EQ(r.cm.events().size(), 1u);
  const CollisionEvent& e = r.cm.events()[0];
  EXPECT_EQ(e.env_body, "obstacle_red");
  EXPECT_GT(e.peak_penetration_m, 0.0);
  EXPECT_GT(e.peak_normal_force_N, 0.0);
  EXPECT_GT(e.duration_s(), 0.1);
  EXPECT_FALSE(e.open);
  EXPECT_FALSE(r.cm.in_contact());
}

TEST(ContactMonitor, FreeMotionGivesNoEvents) {
  Rig r;
  ToolPath p;
  p.t_s = {0.0, 2.0, 4.0};
  p.p_base_m = {r.w.tcp_position_m(), Vec3(-0.05, -0.45, 0.18), Vec3(0.20, -0.40, 0.15)};
  run_tracking(r.w, r.c, r.cm, &p, 5.0);
  EXPECT_TRUE(r.cm.events().empty());
}

TEST(FtSensor, WristSensorReadsTheContactForceWhilePressing) {
  Rig r;
  // Press the probe down onto the top of the red box and hold.
  ToolPath p;
  p.t_s = {0.0, 2.0, 3.0};
  p.p_base_m = {r.w.tcp_position_m(), Vec3(0.06, -0.44, 0.10), Vec3(0.06, -0.44, 0.065)};
  run_tracking(r.w, r.c, r.cm, &p, 4.0);
  ASSERT_TRUE(r.cm.in_contact());
  const int box = r.w.body_id("obstacle_red");
  const Vec3 f_contact = arm_contact_force_base_N(r.w, box);  // MuJoCo's own contact forces
  const Vec3 f_sensor = wrist_contact_force_base_N(r.w);
  EXPECT_GT(arm_contact_normal_force_N(r.w, box), 1.0);
  EXPECT_GT(f_contact.z(), 1.0);  // the box pushes the probe up
  EXPECT_LT((f_sensor - f_contact).norm(), 0.02 * f_contact.norm() + 0.1)
      << "sensor " << f_sensor.transpose() << " contacts " << f_contact.transpose();
}

TEST(FtSensor, FreeProbeReadsNoContactForce) {
  Rig r;
  run_tracking(r.w, r.c, r.cm, nullptr, 0.5);
  EXPECT_LT(wrist_contact_force_base_N(r.w).norm(), 0.05);
}

}  // namespace
}  // namespace pcavr::sim
