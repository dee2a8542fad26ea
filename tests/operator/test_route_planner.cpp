#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/rng.hpp"
#include "operator/box_cloud.hpp"
#include "operator/motor_laws.hpp"
#include "operator/route_planner.hpp"

namespace pcavr::op {
namespace {

// A table top (z = 0) and a wall standing on it between x = -0.02 and 0.02, 0.15 m high and
// 0.2 m long in y, seen exactly (no perception noise).
PerceivedSpace table_and_wall() {
  cloud::PointCloud c;
  add_box(c, Vec3(-0.3, -0.3, -0.01), Vec3(0.3, 0.3, 0.0), 0);
  add_box(c, Vec3(-0.02, -0.1, 0.0), Vec3(0.02, 0.1, 0.15), 0);
  PerceptionNoise exact;
  exact.depth_sd_m = exact.lateral_sd_m = 0;
  Rng rng = make_rng(1, 1);
  return PerceivedSpace(c, {}, Vec3(-0.25, -0.25, -0.05), Vec3(0.25, 0.25, 0.25), 0.01, exact, rng);
}

// A plan whose cost is the steering time beyond a 1 cm tool, at widths of at least 2 cm, with no
// caution margin it could steer outside of: per metre 1 + clearance_cost_m / max(free, 2 cm).
RoutePlan steering_plan(double clearance_cost_m) {
  RoutePlan p;
  p.reach_speed_m_per_s = clearance_cost_m;
  p.steering_b_s = 1.0;
  p.width_fraction = 0.5;
  p.tool_radius_m = 0.01;
  p.width_floor_m = 0.02;
  return p;
}

// The least clearance along a polyline (sampled every millimetre).
double least_clearance(const PerceivedSpace& s, const std::vector<Vec3>& route) {
  double least = 1e9;
  for (std::size_t i = 1; i < route.size(); ++i) {
    const int n = std::max(1, static_cast<int>((route[i] - route[i - 1]).norm() / 0.001));
    for (int k = 0; k <= n; ++k) least = std::min(least, s.clearance_m(route[i - 1] + (route[i] - route[i - 1]) * (double(k) / n)));
  }
  return least;
}

TEST(RoutePlanner, TheCostFactorIsTheSteeringTimeAtTheFreeWidthBeyondTheTool) {
  const RoutePlan p = steering_plan(0.5);
  EXPECT_DOUBLE_EQ(clearance_cost_factor(p, 0.01 + 0.05), 1.0 + 0.5 / 0.05);
  EXPECT_DOUBLE_EQ(clearance_cost_factor(p, 0.01 + 0.005), 1.0 + 0.5 / 0.02);  // below the floor width
}

TEST(RoutePlanner, BeyondItsCautionMarginTheCostIsTheSteeringTimeOfTheWholeWidthLeft) {
  // v_reach 0.5 m/s, b 0.1 s, a tenth of the free width at least, a 2 cm margin.
  RoutePlan p = steering_plan(0.5);
  p.steering_b_s = 0.1;
  p.width_fraction = 0.1;
  p.caution_margin_m = 0.02;
  // 5 cm free: it steers through 2 x (5 - 2) cm at 0.6 m/s.
  EXPECT_NEAR(clearance_cost_factor(p, 0.01 + 0.05), 1.0 + 0.5 / 0.6, 1e-12);
  // 1.5 cm free, inside the margin: the floor, a tenth of the 2 cm target width on either side.
  EXPECT_NEAR(clearance_cost_factor(p, 0.01 + 0.015), 1.0 + 0.5 / 0.04, 1e-12);
  // The same as the corridor the operator steers through (advance_route uses the same law).
  EXPECT_NEAR(clearance_cost_factor(p, 0.01 + 0.05),
              1.0 + 0.5 / steering_speed_m_per_s(steering_corridor_m(0.05, 0.02, 0.1, 0.02), 0.1), 1e-12);
}

TEST(RoutePlanner, AGoalBesideASurfaceStillGetsARouteAroundTheObstacle) {
  const PerceivedSpace s = table_and_wall();
  // Both ends 2.5 cm above the table, either side of the wall: no level of a 0.4 m clearance
  // (down to 5 cm) lets the route leave them, and the straight line runs through the wall.
  const Vec3 start(-0.12, 0.0, 0.025), goal(0.12, 0.0, 0.025);
  RoutePlan p;
  p.min_clearance_m = 0.4;
  p.floor_clearance_m = 0.011;
  ASSERT_FALSE(segment_clear(s, start, goal, 0.011));
  const std::vector<Vec3> route = plan_route(s, start, goal, p);
  ASSERT_GT(route.size(), 2u);
  EXPECT_EQ(route.front(), start);
  EXPECT_EQ(route.back(), goal);
  // It keeps the ends' clearance less a voxel all the way (it goes round or over the wall).
  EXPECT_GE(least_clearance(s, route), std::min(s.clearance_m(start), s.clearance_m(goal)) - 0.01 - 0.001);
}

TEST(RoutePlanner, ACostlierClearanceKeepsTheShortenedRouteFartherFromTheWall) {
  const PerceivedSpace s = table_and_wall();
  const Vec3 start(-0.12, 0.0, 0.08), goal(0.12, 0.0, 0.08);
  RoutePlan p = steering_plan(0.0);
  p.min_clearance_m = 0.03;
  const std::vector<Vec3> tight = plan_route(s, start, goal, p);
  p.reach_speed_m_per_s = 1.0;
  const std::vector<Vec3> wide = plan_route(s, start, goal, p);
  const double c_tight = least_clearance(s, tight), c_wide = least_clearance(s, wide);
  EXPECT_GE(c_tight, 0.03 - 0.001);              // every route keeps the level it was found at
  EXPECT_LT(c_tight, 0.03 + 0.01);               // shortened to the level without a cost
  EXPECT_GT(c_wide, c_tight + 0.01);             // the steering-time cost keeps a wider corridor
}

// A table and five boxes of random sizes and places on it, seen exactly.
PerceivedSpace random_boxes(std::uint64_t seed) {
  cloud::PointCloud c;
  add_box(c, Vec3(-0.3, -0.3, -0.01), Vec3(0.3, 0.3, 0.0), 0);
  Rng rng = make_rng(seed, 7);
  std::uniform_real_distribution<double> centre(-0.15, 0.15), half(0.01, 0.05), height(0.03, 0.18);
  for (int b = 0; b < 5; ++b) {
    const double x = centre(rng), y = centre(rng), hx = half(rng), hy = half(rng);
    add_box(c, Vec3(x - hx, y - hy, 0.0), Vec3(x + hx, y + hy, height(rng)), 0);
  }
  PerceptionNoise exact;
  exact.depth_sd_m = exact.lateral_sd_m = 0;
  Rng none = make_rng(1, 1);
  return PerceivedSpace(c, {}, Vec3(-0.2, -0.2, -0.02), Vec3(0.2, 0.2, 0.24), 0.01, exact, none);
}

TEST(RoutePlanner, TheBoundedCostToGoFindsDijkstrasVoxelRouteWithFewerPops) {
  // Steering costs from none (the bound is the bare distance) to the narrow-corridor operator of
  // Environment I (a margin wider than any free space), with and without a side preference.
  long bounded = 0, dijkstra = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const PerceivedSpace s = random_boxes(seed);
    for (const double cost : {0.0, 0.2, 1.0}) {
      RoutePlan p = steering_plan(cost);
      p.side = seed % 2 ? 0.7 : -0.3;
      const Vec3 start(-0.17, -0.17, 0.015), goal(0.16, 0.15, 0.02);  // both near the table
      VoxelRouteStats with_bound, without;
      const std::vector<Vec3> a = voxel_route(s, start, goal, 0.011, p, false, CostToGo::kShellBound, &with_bound);
      const std::vector<Vec3> b = voxel_route(s, start, goal, 0.011, p, false, CostToGo::kNone, &without);
      ASSERT_FALSE(b.empty()) << "seed " << seed;
      EXPECT_EQ(a, b) << "seed " << seed << ", cost " << cost;
      EXPECT_LE(with_bound.expanded, without.expanded) << "seed " << seed << ", cost " << cost;
      bounded += with_bound.expanded;
      dijkstra += without.expanded;
    }
  }
  EXPECT_LT(bounded, dijkstra * 3 / 4);  // 0.03 to 0.91 of them here, least where the costs are even
}

}  // namespace
}  // namespace pcavr::op
