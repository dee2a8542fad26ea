#pragma once
// Whether the route planner's A* can reach the goal at a clearance, without running it: a flood
// over the same voxels (26-connected, clearance at least the level, the goal voxel always
// allowed). An A* that cannot reach the goal visits every voxel it can reach before it gives up
// (a flood with a heap and the step costs); this answers the same question for every level at
// once, each lower level resuming from the voxels the higher one turned away, so that only the
// level the route is planned at runs A* (route_planner.cpp). The route is the same.
#include <vector>

#include "core/math.hpp"
#include "operator/perceived_space.hpp"

namespace pcavr::op {

// The index of the first of `levels_m` (descending clearances, m) at which voxel `goal` can be
// reached from voxel `start`, or -1 when it cannot at any. A start in the goal voxel reaches it
// at the first level.
int first_reachable_level(const PerceivedSpace& space, const Eigen::Vector3i& start, const Eigen::Vector3i& goal,
                          const std::vector<double>& levels_m);

}  // namespace pcavr::op
