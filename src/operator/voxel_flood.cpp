#include "operator/voxel_flood.hpp"

#include <cstdint>

namespace pcavr::op {

int first_reachable_level(const PerceivedSpace& s, const Eigen::Vector3i& start, const Eigen::Vector3i& goal,
                          const std::vector<double>& levels_m) {
  if (levels_m.empty()) return -1;
  if (start == goal) return 0;
  const Eigen::Vector3i n = s.dims();
  const std::size_t total = static_cast<std::size_t>(n.x()) * static_cast<std::size_t>(n.y()) * static_cast<std::size_t>(n.z());
  enum : std::uint8_t { kUnseen = 0, kReached = 1, kTurnedAway = 2 };
  std::vector<std::uint8_t> state(total, kUnseen);
  const std::size_t ig = s.index(goal.x(), goal.y(), goal.z());
  std::vector<Eigen::Vector3i> queue{start}, turned_away;
  state[s.index(start.x(), start.y(), start.z())] = kReached;
  for (std::size_t level = 0; level < levels_m.size(); ++level) {
    const double c = levels_m[level];
    // Voxels a higher level turned away that this one lets in join the flood.
    std::size_t kept = 0;
    for (const Eigen::Vector3i& v : turned_away) {
      if (!(s.voxel_clearance_m(v.x(), v.y(), v.z()) < c)) {  // as A*'s test, NaN included
        state[s.index(v.x(), v.y(), v.z())] = kReached;
        queue.push_back(v);
      } else {
        turned_away[kept++] = v;
      }
    }
    turned_away.resize(kept);
    while (!queue.empty()) {
      const Eigen::Vector3i v = queue.back();
      queue.pop_back();
      for (int dk = -1; dk <= 1; ++dk)
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            const int a = v.x() + di, b = v.y() + dj, e = v.z() + dk;
            if (a < 0 || b < 0 || e < 0 || a >= n.x() || b >= n.y() || e >= n.z()) continue;
            const std::size_t nb = s.index(a, b, e);
            if (state[nb] != kUnseen) continue;
            if (nb == ig) return static_cast<int>(level);
            if (!(s.voxel_clearance_m(a, b, e) < c)) {
              state[nb] = kReached;
              queue.emplace_back(a, b, e);
            } else {
              state[nb] = kTurnedAway;
              turned_away.emplace_back(a, b, e);
            }
          }
    }
  }
  return -1;
}

}  // namespace pcavr::op
