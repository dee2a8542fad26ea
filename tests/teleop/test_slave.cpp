// Slave stage: route -> path follower -> arm controller -> MuJoCo, against MuJoCo's own state.
#include <gtest/gtest.h>

#include "teleop/slave.hpp"

namespace pcavr::teleop {
namespace {

struct Slave {
  Scenario sc = load_scenario("config/scenarios/paper000_T1_env2.yaml");
  SlaveModel model;
  SlaveState state;
  Slave() : state(make_state()) {}
  SlaveState make_state() {
    auto rig = load_rig(sc);
    const Quat q(rig->world().tcp_rotation());
    rig->settle_tool_at(Vec3(0.15, -0.35, 0.10), q);
    model = make_slave_model(sc, *rig, q);
    return make_slave_state(sc, std::move(rig));
  }
  Vec3 tick(const Vec3& route) {
    const Vec3 ree = slave_begin(state);
    last = slave_end(model, state, route);
    return ree;
  }
  SlaveOutput last;
};

TEST(SlaveStep, TheToolFollowsAFixedRoutePointToWithinAMillimetre) {
  Slave s;
  const Vec3 goal(0.10, -0.35, 0.05);  // 7 cm from the start, free space
  Vec3 ree;
  for (int k = 0; k < 2000; ++k) ree = s.tick(goal);
  EXPECT_LT((ree - goal).norm(), 1e-3);
  EXPECT_LT((s.state.rig->world().tcp_position_m() - goal).norm(), 1e-3);
  EXPECT_FALSE(s.last.collision);
  EXPECT_NEAR(s.state.rig->world().time_s(), 2.0, 1e-9);
}

TEST(SlaveStep, TheFollowerWalksTheRouteAtNoMoreThanTheToolSpeedLimit) {
  Slave s;
  const double v_max = s.state.rig->arm().controller.max_tool_speed_m_per_s;
  Vec3 prev = s.state.follower.target();
  double fastest = 0;
  for (int k = 0; k < 300; ++k) {
    s.tick(Vec3(-0.2, -0.5, 0.1));
    fastest = std::max(fastest, (s.last.target_m - prev).norm() / s.model.dt_s);
    prev = s.last.target_m;
  }
  EXPECT_LE(fastest, v_max * (1 + 1e-9));
  EXPECT_GT(fastest, 0.5 * v_max);
}

TEST(SlaveStep, ARouteIntoTheRedBoxIsACollisionAsMuJoCoSeesIt) {
  Slave s;
  const int red = s.state.rig->world().body_id("obstacle_red");
  bool collided = false;
  for (int k = 0; k < 4000 && !collided; ++k) {
    s.tick(Vec3(0.06, -0.44, 0.0));  // inside the box (top at 0.06 m)
    collided = s.last.collision;
  }
  EXPECT_TRUE(collided);
  EXPECT_TRUE(s.state.rig->contacts().touching(red));
}

}  // namespace
}  // namespace pcavr::teleop
