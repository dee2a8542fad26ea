#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "operator/box_cloud.hpp"
#include "operator/device.hpp"
#include "operator/motor_laws.hpp"
#include "operator/scripted_operator.hpp"
#include "operator/simulated_operator.hpp"

namespace pcavr::op {
namespace {

struct Result {
  double time_s = -1;
  Vec3 final_ree = Vec3::Zero();
  int submovements = 0;
  std::vector<Vec3> route;  // the end effector every 10 ms
};

struct Scene {
  const cloud::PointCloud* display = nullptr;  // what the screen shows
  Vec3 push = Vec3::Zero();                     // an extra device force (device frame) the motors render
  // A force (base frame) the device renders as a function of the end effector (an attraction, say).
  std::function<Vec3(const Vec3&)> field;
  Vec3 start = Vec3(0.15, -0.35, 0.10);
  int ticks = 12000;
  double tolerance_m = 0.02;
};

// An ideal slave: the end effector is exactly where the mapping puts the stylus.
Result run_ideal(const OperatorProfile& prof, std::uint64_t seed, const Vec3& target, const Scene& setup = {}) {
  MasterSlaveMapping map(MappingSettings{});
  DeviceSpec dev;
  DeviceState ds;
  ds.p_device_m = Vec3(0.02, 0.01, -0.02);
  map.index(ds.p_device_m, setup.start);
  SimulatedOperator op(prof, map, Vec3(0, 1, -0.4), seed, 0.001, setup.tolerance_m);
  Result r;
  Vec3 felt = Vec3::Zero();
  for (int k = 0; k < setup.ticks; ++k) {
    OperatorView v;
    v.t_s = k * 0.001;
    v.p_device_m = measured_position(dev, ds);
    v.v_device_m_per_s = ds.v_device_m_per_s;
    v.p_ree_base_m = map.robot_position_m(v.p_device_m);
    v.p_target_base_m = target;
    v.display_cloud = setup.display;
    v.f_felt_base_N = felt;
    const OperatorAction a = op.act(v);
    const Vec3 f_base = setup.field ? setup.field(v.p_ree_base_m) : Vec3::Zero();
    felt = map.to_base(renderable_force(dev, ds, setup.push + map.to_device(f_base), 0.001));
    step_device(dev, ds, a.f_hand_device_N, 0.001, a.hand_mass_kg);
    if (k % 10 == 0) r.route.push_back(v.p_ree_base_m);
    if (r.time_s < 0 && (v.p_ree_base_m - target).norm() < setup.tolerance_m && a.done) r.time_s = v.t_s;
  }
  r.final_ree = map.robot_position_m(ds.p_device_m);
  r.submovements = op.submovements();
  return r;
}

// Closest approach of a route to a box (m; 0 inside).
double distance_to_box(const std::vector<Vec3>& route, const Vec3& lo, const Vec3& hi) {
  double best = 1e9;
  for (const Vec3& p : route) best = std::min(best, (p - p.cwiseMax(lo).cwiseMin(hi)).norm());
  return best;
}

TEST(SimulatedOperator, ReachesTheTargetWithBothProfiles) {
  const Vec3 target(-0.05, -0.55, -0.02);
  for (const char* name : {"experienced", "novice"}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const Result r = run_ideal(operator_profile(name), seed, target);
      EXPECT_GT(r.time_s, 0.3) << name << " seed " << seed;
      EXPECT_LT(r.time_s, 8.0) << name << " seed " << seed;
      EXPECT_LT((r.final_ree - target).norm(), 0.02) << name << " seed " << seed;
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

TEST(SimulatedOperator, TheRouteIsPlannedWhenTheReachStartsAReactionTimeAfterTheFirstLook) {
  // It plans with how sure it is of its position once it has felt what the device does at rest
  // (in Environment II the guidance): so not at the first look, but when the reach starts.
  cloud::PointCloud table;
  add_box(table, Vec3(-0.3, -0.7, -0.12), Vec3(0.3, -0.2, -0.10), 0);
  const OperatorProfile prof = operator_profile("experienced");
  MasterSlaveMapping map(MappingSettings{});
  const Vec3 p_device0(0.02, 0.01, -0.02), start(0.15, -0.35, 0.10);
  map.index(p_device0, start);
  SimulatedOperator op(prof, map, Vec3(0, 1, -0.4), 1, 0.001, 0.02);
  OperatorView v;
  v.p_device_m = p_device0;
  v.p_ree_base_m = start;
  v.p_target_base_m = Vec3(-0.05, -0.55, -0.02);
  v.display_cloud = &table;
  const int delay_ticks = static_cast<int>(std::lround(prof.reaction_delay_s / 0.001));
  for (int k = 0; k < delay_ticks; ++k) {
    v.t_s = k * 0.001;
    op.act(v);
    ASSERT_TRUE(op.route_base_m().empty()) << "planned at t = " << v.t_s << " s";
  }
  v.t_s = delay_ticks * 0.001;
  op.act(v);
  ASSERT_GE(op.route_base_m().size(), 2u);
  EXPECT_EQ(op.route_base_m().front(), start);  // from where the hand was at the first look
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
  Scene pushed_setup;
  pushed_setup.push = Vec3(0.8, 0, 0);
  const Result pushed = run_ideal(operator_profile("experienced"), 2, target, pushed_setup);
  double max_dx = 0;
  for (std::size_t i = 0; i < std::min(free.route.size(), pushed.route.size()); ++i)
    max_dx = std::max(max_dx, pushed.route[i].x() - free.route[i].x());
  EXPECT_GT(max_dx, 0.005);  // more than 5 mm on the robot side
}

TEST(SimulatedOperator, RoutesAroundAnObstacleItSeesAndHitsOneTheDisplayLeavesOut) {
  // A block on the straight line from the start to the target.
  const Vec3 start(0.15, -0.35, 0.10), target(-0.15, -0.35, 0.10);
  const Vec3 lo(-0.03, -0.40, 0.05), hi(0.03, -0.30, 0.15);
  cloud::PointCloud shown;
  add_box(shown, lo, hi, 1);
  cloud::PointCloud hidden = shown;  // the same block, all but one point removed from the view
  hidden.p_m.resize(1);
  hidden.label.resize(1);
  hidden.p_m[0] = Eigen::Vector3f(0.3f, -0.1f, 0.3f);  // far away
  OperatorFit fit;  // a sharp-eyed operator: what it routes around is where the block is
  fit.caution_gain = 0.5;
  fit.depth_sd_scale = 0.05;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Scene seen;
    seen.display = &shown;
    seen.start = start;
    Scene unseen = seen;
    unseen.display = &hidden;
    const Result around = run_ideal(operator_profile("experienced", fit), seed, target, seen);
    const Result through = run_ideal(operator_profile("experienced", fit), seed, target, unseen);
    // Its plan keeps the tool's radius and a margin; the hand, an impedance about the plan, cuts
    // the corners by a few mm.
    EXPECT_GT(distance_to_box(around.route, lo, hi), 0.005) << "seed " << seed;
    EXPECT_LT(distance_to_box(through.route, lo, hi), 0.001) << "seed " << seed;
    EXPECT_LT((around.final_ree - target).norm(), 0.02) << "seed " << seed;
  }
}

TEST(SimulatedOperator, NarrowerPerceivedCorridorsArePassedMoreSlowly) {
  // Two walls beside the straight route from x = 0.15 to x = -0.25; the pass between them
  // (x from 0.05 to -0.15) takes longer as the gap narrows (steering law: speed ~ width).
  const Vec3 start(0.15, -0.35, 0.10), target(-0.25, -0.35, 0.10);
  OperatorFit fit;
  fit.caution_gain = 0.0;  // the corridor is the clearance itself, seen sharply
  fit.depth_sd_scale = 0.05;
  fit.width_fraction = 1e-4;
  double previous = 0;
  for (const double corridor : {0.08, 0.04, 0.02}) {  // free width for the tool centre (its map has 1 cm voxels)
    const double half_gap = 0.5 * corridor + 0.01;     // + the tool radius
    cloud::PointCloud walls;
    // Slabs out to the edges of its map and above it: the corridor is the only way through.
    add_box(walls, Vec3(-0.15, -0.35 + half_gap, -0.2), Vec3(0.05, -0.0, 0.45), 1);
    add_box(walls, Vec3(-0.15, -0.70, -0.2), Vec3(0.05, -0.35 - half_gap, 0.45), 2);
    Scene s;
    s.display = &walls;
    s.start = start;
    const Result r = run_ideal(operator_profile("experienced", fit), 1, target, s);
    double enter = -1, leave = -1;
    for (std::size_t i = 0; i < r.route.size(); ++i) {
      if (enter < 0 && r.route[i].x() < 0.05) enter = 0.01 * static_cast<double>(i);
      if (leave < 0 && r.route[i].x() < -0.15) leave = 0.01 * static_cast<double>(i);
    }
    ASSERT_GT(leave, enter) << "corridor " << corridor;
    const double pass = leave - enter;
    std::printf("corridor %.3f m: pass %.3f s\n", corridor, pass);
    EXPECT_GT(pass, 1.3 * previous) << "corridor " << corridor;  // halving the width: clearly slower
    previous = pass;
  }
}

TEST(SimulatedOperator, AnAttractionBesideTheTargetMovesWhereItEnds) {
  // A pull (0.3 N, as a guidance force) towards a point 3 cm beside the target: the operator
  // takes it as the target's bearing and ends nearer that point than without it.
  const Vec3 target(-0.10, -0.45, 0.05), beside = target + Vec3(0, 0, 0.03);
  double shift = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    Scene plain;
    plain.ticks = 6000;
    Scene pulled = plain;
    pulled.field = [&](const Vec3& p) {
      const Vec3 d = beside - p;
      return d.norm() > 1e-6 ? Vec3(0.3 * d.normalized()) : Vec3(Vec3::Zero());
    };
    const Result a = run_ideal(operator_profile("experienced"), seed, target, plain);
    const Result b = run_ideal(operator_profile("experienced"), seed, target, pulled);
    shift += (b.final_ree - a.final_ree).dot(Vec3::UnitZ()) / 4.0;
  }
  EXPECT_GT(shift, 0.002);  // on average over 2 mm towards the point it was pulled to
}

TEST(MotorLaws, ABearingAgreeingWithTheEstimatePullsItOntoTheRayByTheCueWeights) {
  // Estimate 0.3 m ahead, sd 5 cm; a bearing 2 cm off it at that range, sd 1 cm: Ernst & Banks'
  // weight of the bearing is 25 / 26, so the estimate moves 25/26 of the way onto the ray.
  const Vec3 from(0, 0, 0), estimate(0.3, 0.02, 0);
  const Vec3 fused = fuse_bearing(estimate, 0.05, from, Vec3::UnitX(), 0.01);
  EXPECT_NEAR(fused.x(), 0.3, 1e-12);
  EXPECT_NEAR(fused.y(), 0.02 / 26.0, 1e-12);
  EXPECT_NEAR(fused.z(), 0.0, 1e-12);
}

TEST(MotorLaws, ABearingThatContradictsTheEstimateLeavesItWhereItWas) {
  // Beyond 3 combined sds (here 3 * hypot(5, 1) cm = 15.3 cm), and pointing away from it, a
  // bearing is not fused (robust cue integration); before, a pull across the target's direction
  // put the target at the hand.
  const Vec3 from(0, 0, 0), estimate(0.3, 0.0, 0);
  const Vec3 across = Vec3(0.3, 0.6, 0).normalized();  // the ray passes 26.8 cm from the estimate
  EXPECT_EQ(fuse_bearing(estimate, 0.05, from, across, 0.01), estimate);
  EXPECT_EQ(fuse_bearing(estimate, 0.05, from, -Vec3::UnitX(), 0.01), estimate);
  const Vec3 near_gate = Vec3(0.3, 0.14, 0).normalized();  // 12.8 cm off: still fused
  EXPECT_GT((fuse_bearing(estimate, 0.05, from, near_gate, 0.01) - estimate).y(), 0.05);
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
