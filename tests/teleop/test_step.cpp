// The loop as a model, a state and a step: build once, set a state, step, assert.
#include <gtest/gtest.h>

#include "operator/scripted_operator.hpp"
#include "teleop/loop.hpp"
#include "teleop/outputs.hpp"

namespace pcavr::teleop {
namespace {

TEST(Step, SteppingByHandGivesTheRunOfRunScenario) {
  const Scenario sc = load_scenario("config/scenarios/paper000_T2_env2.yaml", {"duration_s=0.5", "stop_when_done=false"});
  const RunResult whole = run_scenario(sc);
  Loop loop = make_loop(sc);
  while (!loop.state.done) step(loop.model, loop.state);
  EXPECT_EQ(loop.state.tick, 500);
  const RunResult by_hand = finish_run(loop.model, loop.state, 0.0);
  EXPECT_EQ(trajectory_csv(by_hand), trajectory_csv(whole));
}

TEST(Step, OneStepAdvancesOneTickFromTheSettledStart) {
  const Scenario sc = load_scenario("config/scenarios/paper000_T1_env2.yaml");
  Loop loop = make_loop(sc);
  const Vec3 start = loop.model.start_m;
  const Vec3 site(0.15, -0.35, 0.10);  // the scene's start site S
  EXPECT_LT((start - site).norm(), 0.002);
  step(loop.model, loop.state);
  EXPECT_EQ(loop.state.tick, 1);
  EXPECT_EQ(loop.state.last.t_s, 0.0);
  ASSERT_EQ(loop.state.recording.trajectory.size(), 1u);
  // The mapping was indexed at the start: the HIP starts where the tool is, to within the
  // encoder's resolution times the mapping gain.
  EXPECT_LT((loop.state.last.hip_m - start).norm(), 1e-3);
  EXPECT_NEAR(loop.state.slave.rig->world().time_s(), 0.001, 1e-12);
}

TEST(Step, AnOperatorSetIntoTheStatePushesIntoTheObstacleAndTheProxyStaysOutside) {
  // Environment II over the red box (top at z = 0.06 m). The operator is state like any other:
  // this one holds the stylus and lowers the HIP from above the box to 2 cm inside its top.
  const Scenario sc = load_scenario("config/scenarios/scripted_through_red_env2.yaml");
  Loop loop = make_loop(sc);
  loop.state.master.oper = std::make_unique<op::ScriptedOperator>(
      op::timed_by_speed({Vec3(0.06, -0.44, 0.10), Vec3(0.06, -0.44, 0.04)}, 0.05), op::PathFrame::kWorld,
      *loop.state.master.mapping);
  while (loop.state.last.t_s < 1.5) step(loop.model, loop.state);
  const TickRecord& now = loop.state.last;
  EXPECT_LT(now.hip_m.z(), 0.0405);  // the HIP is inside the box
  const double r = sc.haptics.regional.tool_radius_m;
  EXPECT_GE(now.proxy_m.z() - 0.06, r);  // the tool sphere is outside it
  EXPECT_TRUE(now.in_contact);
  EXPECT_GT(now.f_regional_N.z(), 0.5);  // the force pushes the hand out, upwards
  EXPECT_LT(now.f_regional_N.head<2>().norm(), 0.2 * now.f_regional_N.z());
}

TEST(Step, EnvironmentIHasNoConstraintsTheProxyIsTheHip) {
  const Scenario sc = load_scenario("config/scenarios/scripted_through_red_env1.yaml");
  Loop loop = make_loop(sc);
  for (int i = 0; i < 50; ++i) {
    step(loop.model, loop.state);
    ASSERT_EQ(loop.state.last.proxy_m, loop.state.last.hip_m);
    ASSERT_EQ(loop.state.last.f_device_N, Vec3::Zero());
  }
}

}  // namespace
}  // namespace pcavr::teleop
