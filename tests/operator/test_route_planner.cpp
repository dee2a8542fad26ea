#include <gtest/gtest.h>

#include <algorithm>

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

}  // namespace
}  // namespace pcavr::op
