#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "sim/rig.hpp"

namespace pcavr::sim {
namespace {

Vec3 site_position_m(const World& w, const char* name) {
  const int id = mj_name2id(w.model(), mjOBJ_SITE, name);
  EXPECT_GE(id, 0) << name;
  const mjtNum* p = w.data()->site_xpos + 3 * id;
  return Vec3(p[0], p[1], p[2]);
}

std::string message_of(const std::string& scene, const std::string& arm) {
  try {
    Rig rig(scene, arm);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Rig, LoadsTheSceneTheArmAndAControllerAtTheHomePose) {
  Rig rig("scenes/workcell.xml", "config/arm.yaml");
  EXPECT_EQ(rig.world().scene_path(), "scenes/workcell.xml");
  EXPECT_EQ(rig.arm().urdf, "models/lwa4d.urdf");
  // The controller's reference starts where the tool is.
  EXPECT_LT((rig.controller().reference_tcp_m() - rig.world().tcp_position_m()).norm(), 1e-9);
  EXPECT_TRUE(rig.contacts().events().empty());
  EXPECT_EQ(rig.world().time_s(), 0.0);
}

// The home pose is at S, so the tool first goes to a free point above the obstacles, then back.
void expect_settled_at(Rig& rig, const Vec3& p_base_m, const Quat& q_tool, double tol_m) {
  ASSERT_GT((rig.world().tcp_position_m() - p_base_m).norm(), tol_m) << "the tool must start away from the goal";
  rig.settle_tool_at(p_base_m, q_tool, 6.0, tol_m);
  EXPECT_LT((rig.world().tcp_position_m() - p_base_m).norm(), tol_m);
  EXPECT_EQ(rig.world().time_s(), 0.0);
  EXPECT_TRUE(rig.contacts().events().empty());
  EXPECT_FALSE(rig.contacts().in_contact());
  // The reference restarts at the arm's state: holding still is the controller's target.
  EXPECT_LT((rig.controller().target_m() - rig.world().tcp_position_m()).norm(), 1e-3);
  // Orientation kept: the tool frame turned by less than a degree.
  EXPECT_LT(Quat(rig.world().tcp_rotation()).angularDistance(q_tool), 1.0 * 3.14159265358979 / 180.0);
}

TEST(Rig, SettleToolAtBringsTheToolWithinToleranceAndRestartsTimeAndContacts) {
  Rig rig("scenes/workcell.xml", "config/arm.yaml");
  const Vec3 start = site_position_m(rig.world(), "S");
  const Quat q_tool(rig.world().tcp_rotation());
  const double tol_m = 0.002;
  expect_settled_at(rig, Vec3(-0.05, -0.50, 0.18), q_tool, tol_m);
  expect_settled_at(rig, start, q_tool, tol_m);
}

TEST(Rig, SettleToolAtWithinToleranceDoesNotMoveTheArm) {
  Rig rig("scenes/workcell.xml", "config/arm.yaml");
  const VecX q0 = rig.world().arm_q_rad();
  rig.settle_tool_at(rig.world().tcp_position_m(), Quat(rig.world().tcp_rotation()));
  EXPECT_EQ(rig.world().arm_q_rad(), q0);
  EXPECT_EQ(rig.world().time_s(), 0.0);
}

TEST(Rig, RunTrackingOnTheRigRecordsItsContacts) {
  Rig rig("scenes/workcell.xml", "config/arm.yaml");
  // Straight down through the red box (top at z = 0.06): one event in the rig's own monitor.
  ToolPath p;
  p.t_s = {0.0, 2.0, 3.5};
  p.p_base_m = {rig.world().tcp_position_m(), Vec3(0.06, -0.44, 0.15), Vec3(0.06, -0.44, 0.0)};
  const TrackingStats st = run_tracking(rig, &p, 3.5);
  EXPECT_EQ(st.steps, std::lround(3.5 / rig.world().timestep_s()));
  ASSERT_FALSE(rig.contacts().events().empty());
  EXPECT_EQ(rig.contacts().events()[0].env_body, "obstacle_red");
}

TEST(Rig, AMissingSceneOrArmFileIsAnInputErrorNamingIt) {
  const std::string scene = message_of("scenes/no_such_scene.xml", "config/arm.yaml");
  EXPECT_NE(scene.find("scenes/no_such_scene.xml"), std::string::npos) << scene;
  const std::string arm = message_of("scenes/workcell.xml", "config/no_such_arm.yaml");
  EXPECT_NE(arm.find("config/no_such_arm.yaml"), std::string::npos) << arm;
}

}  // namespace
}  // namespace pcavr::sim
