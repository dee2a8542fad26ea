#pragma once
// How the simulated operator plans its reach around what it perceives: a shortest route over the
// perceived free space (A* on the clearance field's voxels, 26-connected), with a cost that grows
// as the clearance shrinks -- people keep away from obstacles they can see -- and a small seeded
// preference for one side, so that operators do not all pass an obstacle the same way. The
// route is then shortened to the via-points a person would aim at (straight segments that keep
// the clearance).
#include <limits>
#include <vector>

#include "core/math.hpp"
#include "operator/perceived_space.hpp"

namespace pcavr::op {

struct RoutePlan {
  double min_clearance_m = 0.0;   // the clearance the route keeps (tool centre to perceived obstacle)
  double floor_clearance_m = 0.0; // the least it accepts at all (the tool must fit): see plan_route
  // A step costs length x (1 + v_reach / v_steer(clearance)): in units of 1 / v_reach, the time per
  // metre of a reach at v_reach plus the steering law's at the corridor of steering_corridor_m
  // (motor_laws.hpp) beyond the tool (see SimulatedOperator::plan_reach and advance_route).
  double reach_speed_m_per_s = 0.2;
  double steering_b_s = 0.1;
  double caution_margin_m = std::numeric_limits<double>::infinity();  // none fits: always the floor
  double width_fraction = 0.1;
  double tool_radius_m = 0.0;
  double width_floor_m = 1e-3;
  double side = 0.0;             // -1..1: preference for the left (-) or right (+) of the straight line
  double side_weight = 0.1;      // at most this fraction more cost on the other side
};

// The step cost factor of a voxel at `clearance_m` (without the side preference).
double clearance_cost_factor(const RoutePlan& plan, double clearance_m);

// Via-points from `start_m` to `goal_m` (both included). When no route keeps the clearance, the
// clearance is halved (up to three times), then lowered to what the route's two ends allow (a
// voxel less than the tighter end's, never below floor_clearance_m), and only when that fails too
// the straight line is returned. The via-points pull the voxel route straight only where that
// comes no nearer to what it perceives than the voxels they replace (less half a voxel): the
// route keeps the corridor its cost chose.
std::vector<Vec3> plan_route(const PerceivedSpace& space, const Vec3& start_m, const Vec3& goal_m, const RoutePlan& plan);

// The lower bound on the cost to go that orders A*'s open list: kShellBound (route_planner.cpp)
// or none (Dijkstra's order: the same route, for tests that compare the two).
enum class CostToGo { kShellBound, kNone };
struct VoxelRouteStats {
  long pops = 0;      // entries taken off the open list, stale ones included
  long expanded = 0;  // voxels expanded (more than once where a later route to one is cheaper)
};

// A* over the voxels whose clearance is at least `clearance_m` (the start and goal voxels always
// allowed), 26-connected, each step costing its length x the factor of the voxel it enters (with
// the side preference). Returns voxel centres from start to goal; when the goal cannot be reached,
// empty, or with `to_nearest` the route to the reached voxel nearest the goal, then the goal.
std::vector<Vec3> voxel_route(const PerceivedSpace& space, const Vec3& start_m, const Vec3& goal_m, double clearance_m,
                              const RoutePlan& plan, bool to_nearest = false, CostToGo cost_to_go = CostToGo::kShellBound,
                              VoxelRouteStats* stats = nullptr);

// Whether the straight segment keeps `clearance_m` everywhere (sampled at half a voxel).
bool segment_clear(const PerceivedSpace& space, const Vec3& a_m, const Vec3& b_m, double clearance_m);

}  // namespace pcavr::op
