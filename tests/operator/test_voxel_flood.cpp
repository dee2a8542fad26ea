#include <gtest/gtest.h>

#include <deque>
#include <random>

#include "core/rng.hpp"
#include "operator/box_cloud.hpp"
#include "operator/voxel_flood.hpp"

namespace pcavr::op {
namespace {

// Whether A*'s voxels at clearance c (26-connected, the goal voxel always allowed) join start to
// goal: a plain breadth-first search, one level at a time.
bool reachable(const PerceivedSpace& s, const Eigen::Vector3i& start, const Eigen::Vector3i& goal, double c) {
  if (start == goal) return true;
  const Eigen::Vector3i n = s.dims();
  std::vector<bool> seen(static_cast<std::size_t>(n.prod()), false);
  std::deque<Eigen::Vector3i> q{start};
  seen[s.index(start.x(), start.y(), start.z())] = true;
  while (!q.empty()) {
    const Eigen::Vector3i v = q.front();
    q.pop_front();
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const Eigen::Vector3i u = v + Eigen::Vector3i(di, dj, dk);
          if ((u.array() < 0).any() || (u.array() >= n.array()).any() || seen[s.index(u.x(), u.y(), u.z())]) continue;
          if (u == goal) return true;
          if (s.voxel_clearance_m(u.x(), u.y(), u.z()) < c) continue;
          seen[s.index(u.x(), u.y(), u.z())] = true;
          q.push_back(u);
        }
  }
  return false;
}

// A table with a ring wall around the middle of it (open at the top), seen exactly: from outside,
// the inside is reachable only over the wall, so which levels reach it depends on the clearance.
PerceivedSpace walled_table() {
  cloud::PointCloud c;
  add_box(c, Vec3(-0.2, -0.2, -0.01), Vec3(0.2, 0.2, 0.0), 0);
  add_box(c, Vec3(-0.08, -0.08, 0.0), Vec3(0.08, -0.07, 0.12), 0);
  add_box(c, Vec3(-0.08, 0.07, 0.0), Vec3(0.08, 0.08, 0.12), 0);
  add_box(c, Vec3(-0.08, -0.08, 0.0), Vec3(-0.07, 0.08, 0.12), 0);
  add_box(c, Vec3(0.07, -0.08, 0.0), Vec3(0.08, 0.08, 0.12), 0);
  PerceptionNoise exact;
  exact.depth_sd_m = exact.lateral_sd_m = 0;
  Rng rng = make_rng(1, 1);
  return PerceivedSpace(c, {}, Vec3(-0.15, -0.15, -0.02), Vec3(0.15, 0.15, 0.17), 0.01, exact, rng);
}

TEST(VoxelFlood, TheFirstReachableLevelIsTheFirstAtWhichABreadthFirstSearchReachesTheGoal) {
  const PerceivedSpace s = walled_table();
  Rng rng = make_rng(3);
  const Eigen::Vector3i n = s.dims();
  std::uniform_int_distribution<int> ux(0, n.x() - 1), uy(0, n.y() - 1), uz(0, n.z() - 1);
  std::uniform_real_distribution<double> uc(0.0, 0.12);
  int found = 0, none = 0;
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3i a(ux(rng), uy(rng), uz(rng)), b(ux(rng), uy(rng), uz(rng));
    std::vector<double> levels{uc(rng)};
    for (int i = 1; i < 4; ++i) levels.push_back(levels.back() * 0.5);
    int expected = -1;
    for (std::size_t i = 0; i < levels.size() && expected < 0; ++i)
      if (reachable(s, a, b, levels[i])) expected = static_cast<int>(i);
    ASSERT_EQ(first_reachable_level(s, a, b, levels), expected) << "from " << a.transpose() << " to " << b.transpose();
    (expected >= 0 ? found : none) += 1;
  }
  EXPECT_GT(found, 30);  // both answers occur
  EXPECT_GT(none, 30);
}

TEST(VoxelFlood, AStartInTheGoalVoxelReachesItAtTheFirstLevelAndNoLevelsReachNothing) {
  const PerceivedSpace s = walled_table();
  const Eigen::Vector3i v = s.voxel_of(Vec3(0, 0, 0.05));
  EXPECT_EQ(first_reachable_level(s, v, v, {1.0}), 0);
  EXPECT_EQ(first_reachable_level(s, v, s.voxel_of(Vec3(0.12, 0.12, 0.05)), {}), -1);
}

}  // namespace
}  // namespace pcavr::op
