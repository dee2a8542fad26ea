#include <gtest/gtest.h>

#include "operator/device.hpp"
#include "operator/scripted_operator.hpp"
#include "operator/simulated_operator.hpp"

namespace pcavr::op {
namespace {

struct Result {
  double time_s = -1;
  Vec3 final_ree = Vec3::Zero();
  int submovements = 0;
  std::vector<Vec3> route;
};

// An ideal slave: the end effector is exactly where the mapping puts the stylus; `push` is an
// extra device force (device frame) the motors render.
Result run_ideal(const OperatorProfile& prof, std::uint64_t seed, const Vec3& target, const Vec3& push = Vec3::Zero()) {
  MasterSlaveMapping map(MappingSettings{});
  DeviceSpec dev;
  DeviceState ds;
  ds.p_device_m = Vec3(0.02, 0.01, -0.02);
  const Vec3 start(0.15, -0.35, 0.10);
  map.index(ds.p_device_m, start);
  SimulatedOperator op(prof, map, Vec3(0, 1, -0.4), seed, 0.001);
  Result r;
  for (int k = 0; k < 12000; ++k) {
    OperatorView v;
    v.t_s = k * 0.001;
    v.p_device_m = measured_position(dev, ds);
    v.v_device_m_per_s = ds.v_device_m_per_s;
    v.p_ree_base_m = map.robot_position_m(v.p_device_m);
    v.p_target_base_m = target;
    const OperatorAction a = op.act(v);
    renderable_force(dev, ds, push, 0.001);
    step_device(dev, ds, a.f_hand_device_N, 0.001, a.hand_mass_kg);
    if (k % 10 == 0) r.route.push_back(v.p_ree_base_m);
    if (r.time_s < 0 && (v.p_ree_base_m - target).norm() < 0.02 && a.done) r.time_s = v.t_s;
  }
  r.final_ree = map.robot_position_m(ds.p_device_m);
  r.submovements = op.submovements();
  return r;
}

TEST(SimulatedOperator, ReachesTheTargetWithBothProfiles) {
  const Vec3 target(-0.05, -0.55, -0.02);
  for (const char* name : {"experienced", "novice"}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const Result r = run_ideal(operator_profile(name), seed, target);
      EXPECT_GT(r.time_s, 0.3) << name << " seed " << seed;
      EXPECT_LT(r.time_s, 8.0) << name << " seed " << seed;
      EXPECT_LT((r.final_ree - target).norm(), 0.03) << name << " seed " << seed;
      EXPECT_GE(r.submovements, 1);
    }
  }
}

TEST(SimulatedOperator, SameSeedGivesTheSameRouteAndOtherSeedsDiffer) {
  const Vec3 target(0.25, -0.5, 0.0);
  const Result a = run_ideal(operator_profile("novice"), 3, target);
  const Result b = run_ideal(operator_profile("novice"), 3, target);
  const Result c = run_ideal(operator_profile("novice"), 4, target);
  EXPECT_EQ(a.route, b.route);
  EXPECT_NE(a.route, c.route);
}

TEST(SimulatedOperator, NovicesTakeLongerThanExperiencedOperatorsOnAverage) {
  const Vec3 target(-0.2, -0.55, -0.02);
  double t_exp = 0, t_nov = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    t_exp += run_ideal(operator_profile("experienced"), seed, target).time_s;
    t_nov += run_ideal(operator_profile("novice"), seed, target).time_s;
  }
  EXPECT_LT(t_exp, t_nov);
}

TEST(SimulatedOperator, DeviceForceChangesItsPath) {
  // A steady 0.8 N push along device +x (robot +x) deflects the hand mid-reach.
  const Vec3 target(0.0, -0.55, 0.0);
  const Result free = run_ideal(operator_profile("experienced"), 2, target);
  const Result pushed = run_ideal(operator_profile("experienced"), 2, target, Vec3(0.8, 0, 0));
  double max_dx = 0;
  for (std::size_t i = 0; i < std::min(free.route.size(), pushed.route.size()); ++i)
    max_dx = std::max(max_dx, pushed.route[i].x() - free.route[i].x());
  EXPECT_GT(max_dx, 0.005);  // more than 5 mm on the robot side
}

TEST(ScriptedOperator, WorldWaypointsLandOnTheRobotWhereTheScriptSays) {
  MasterSlaveMapping map(MappingSettings{});
  map.index(Vec3(0.01, 0.0, -0.01), Vec3(0.15, -0.35, 0.10));
  ToolPath path = timed_by_speed({Vec3(0.15, -0.35, 0.10), Vec3(0.0, -0.5, 0.05)}, 0.1);
  ScriptedOperator op(path, PathFrame::kWorld, map);
  for (double t : {0.0, 0.7, 1.3, 5.0}) {
    OperatorView v;
    v.t_s = t;
    const OperatorAction a = op.act(v);
    ASSERT_TRUE(a.position_driven);
    EXPECT_LT((map.robot_position_m(a.p_device_m) - path.at(t)).norm(), 1e-12);
  }
  EXPECT_NEAR(path.end_s(), std::hypot(0.15, 0.15, 0.05) / 0.1, 1e-9);
}

}  // namespace
}  // namespace pcavr::op
