#include <gtest/gtest.h>

#include "core/error.hpp"
#include "sim/arm_settings.hpp"
#include "sim/contact_monitor.hpp"
#include "sim/tracking.hpp"
#include "sim/world.hpp"

namespace pcavr::sim {
namespace {

std::string message_of(const std::string& scene) {
  try {
    World::load(scene);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(World, WorkCellCompilesWithTheArmAndItsNamedParts) {
  World w = World::load("scenes/workcell.xml");
  const mjModel* m = w.model();
  EXPECT_EQ(m->opt.timestep, 0.001);
  for (const char* body : {"table", "obstacle_red", "obstacle_green", "obstacle_blue", "target_T1", "target_T2",
                           "target_T3", "marker"})
    EXPECT_GE(w.body_id(body), 0) << body;
  EXPECT_GE(mj_name2id(m, mjOBJ_CAMERA, "kinect"), 0);
  EXPECT_GE(mj_name2id(m, mjOBJ_SITE, "S"), 0);
  // The robot base is the world origin.
  EXPECT_EQ(m->body_pos[3 * w.arm().base_body + 0], 0.0);
  EXPECT_EQ(m->body_pos[3 * w.arm().base_body + 2], 0.0);
}

TEST(World, HomeKeyframePutsTheToolAtTheStartSiteWithoutContact) {
  World w = World::load("scenes/workcell.xml");
  const int s = mj_name2id(w.model(), mjOBJ_SITE, "S");
  const Vec3 p_S(w.data()->site_xpos[3 * s], w.data()->site_xpos[3 * s + 1], w.data()->site_xpos[3 * s + 2]);
  EXPECT_LT((w.tcp_position_m() - p_S).norm(), 0.002);
  EXPECT_EQ(w.data()->ncon, 0);
}

TEST(World, TwoRunsWithTheSameInputsGiveIdenticalStates) {
  auto run = [] {
    World w = World::load("scenes/workcell.xml");
    const ArmSettings s = load_arm_settings("config/arm.yaml");
    ArmController c(w, s.controller, arm_joint_limits(w, s));
    ContactMonitor cm(w);
    c.set_target(Vec3(0.0, -0.45, 0.15));
    run_tracking(w, c, cm, nullptr, 1.5);
    return w.state();
  };
  const WorldState a = run(), b = run();
  EXPECT_EQ(a.qpos, b.qpos);
  EXPECT_EQ(a.qvel, b.qvel);
  EXPECT_EQ(a.ctrl, b.ctrl);
}

TEST(World, StateRestoreReplaysExactly) {
  World w = World::load("scenes/workcell.xml");
  w.data()->ctrl[w.arm().actuator[1]] = 5.0;
  for (int i = 0; i < 100; ++i) w.step();
  const WorldState saved = w.state();
  for (int i = 0; i < 200; ++i) w.step();
  const WorldState first = w.state();
  w.set_state(saved);
  for (int i = 0; i < 200; ++i) w.step();
  EXPECT_EQ(w.state().qpos, first.qpos);
}

TEST(World, MissingSceneIsAnInputErrorNamingTheFile) {
  const std::string msg = message_of("scenes/no_such_scene.xml");
  EXPECT_NE(msg.find("scenes/no_such_scene.xml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
}

TEST(World, MalformedSceneIsAnInputErrorWithMujocosMessage) {
  const std::string msg = message_of("tests/sim/data/malformed_scene.xml");
  EXPECT_NE(msg.find("malformed_scene.xml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("MuJoCo"), std::string::npos) << msg;
}

TEST(World, SceneWithoutTheArmIsAnInputErrorNamingTheMissingPart) {
  const std::string msg = message_of("tests/sim/data/scene_without_arm.xml");
  EXPECT_NE(msg.find("arm_1_joint"), std::string::npos) << msg;
}

}  // namespace
}  // namespace pcavr::sim
