#include "operator/route_planner.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>
#include <queue>

#include "operator/motor_laws.hpp"
#include "operator/voxel_flood.hpp"

namespace pcavr::op {

bool segment_clear(const PerceivedSpace& space, const Vec3& a, const Vec3& b, double clearance_m) {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * space.voxel_m()))));
  for (int i = 0; i <= n; ++i)
    if (space.clearance_m(a + (b - a) * (static_cast<double>(i) / n)) < clearance_m) return false;
  return true;
}

std::vector<Vec3> voxel_route(const PerceivedSpace& s, const Vec3& start, const Vec3& goal, double c_req,
                              const RoutePlan& plan, bool to_nearest, CostToGo cost_to_go, VoxelRouteStats* stats) {
  const Eigen::Vector3i n = s.dims();
  const Eigen::Vector3i vs = s.voxel_of(start), vg = s.voxel_of(goal);
  const std::size_t total = static_cast<std::size_t>(n.x()) * static_cast<std::size_t>(n.y()) * static_cast<std::size_t>(n.z());
  std::vector<float> g(total, std::numeric_limits<float>::infinity());
  std::vector<std::int32_t> parent(total, -1);
  // Side preference: the horizontal normal of the straight line.
  Vec3 lateral = (goal - start).cross(Vec3::UnitZ());
  lateral = lateral.norm() > 1e-9 ? lateral.normalized() : Vec3::UnitX();
  auto cost_factor = [&](const Vec3& c, double clearance) {
    const double off = lateral.dot(c - start);
    const double side = 1.0 + plan.side_weight * 0.5 * (1.0 - std::tanh(plan.side * off / 0.03));
    return side * clearance_cost_factor(plan, clearance);
  };
  // The factor depends on the voxel entered only: computed once per voxel (NaN: not yet), not
  // once per neighbour that enters it (up to 26 times; its tanh was a quarter of a dataset run).
  std::vector<double> factor(total, std::numeric_limits<double>::quiet_NaN());
  // The open list ordered by (f, voxel): f >= 0, so its float bits order as the floats do, and
  // one 64-bit key (f's bits high, the voxel low) orders exactly as the pair would (same pops).
  const auto key = [](float f, std::int32_t id) {
    return (static_cast<std::uint64_t>(std::bit_cast<std::uint32_t>(f)) << 32) | static_cast<std::uint32_t>(id);
  };
  const Vec3 cg = s.centre_m(vg.x(), vg.y(), vg.z());
  // The heuristic bounds the cost to go from below, so the route is the one the bare distance
  // would give while A* pops far fewer voxels. The clearance is an exact distance field, so a
  // voxel r from the goal has at most the goal's clearance + r, and a route crosses every shell
  // of radius r < |v - goal| around the goal: its cost to go is at least the integral of the
  // step-cost factor at (goal clearance + r) over r. The factor falls as the clearance grows (and
  // the side term is at least 1); it is taken at the far end of each half-voxel shell and at most
  // at the widest clearance in the space. Piecewise linear with falling slopes, the bound is also
  // consistent: a step of length L changes it by at most L times the factor of the voxel it enters.
  double widest_m = 0.0;
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i) widest_m = std::max(widest_m, s.voxel_clearance_m(i, j, k));
  const double goal_clearance_m = s.voxel_clearance_m(vg.x(), vg.y(), vg.z()) + 1e-6;  // + the field's rounding
  const double shell_m = 0.5 * s.voxel_m();
  const auto shells = static_cast<std::size_t>(std::ceil((n.cast<double>() * s.voxel_m()).norm() / shell_m)) + 2;
  std::vector<double> bound(shells + 1, 0.0), slope(shells);
  for (std::size_t k = 0; k < shells; ++k) {
    slope[k] = clearance_cost_factor(plan, std::min(goal_clearance_m + static_cast<double>(k + 1) * shell_m, widest_m));
    bound[k + 1] = bound[k] + shell_m * slope[k];
  }
  const bool bounded = cost_to_go == CostToGo::kShellBound;
  const auto h = [&](const Vec3& c) {
    if (!bounded) return 0.0f;
    const double r = (c - cg).norm();
    const std::size_t k = std::min(static_cast<std::size_t>(r / shell_m), shells - 1);
    return static_cast<float>(bound[k] + (r - static_cast<double>(k) * shell_m) * slope[k]);
  };
  std::priority_queue<std::uint64_t, std::vector<std::uint64_t>, std::greater<>> open;
  const auto is = static_cast<std::int32_t>(s.index(vs.x(), vs.y(), vs.z()));
  const auto ig = static_cast<std::int32_t>(s.index(vg.x(), vg.y(), vg.z()));
  g[static_cast<std::size_t>(is)] = 0;
  open.push(key(h(s.centre_m(vs.x(), vs.y(), vs.z())), is));
  const auto nx = static_cast<std::int32_t>(n.x()), nxy = static_cast<std::int32_t>(n.x() * n.y());
  // Voxel centres per axis, the same values as centre_m() (lo + voxel * (i + 0.5), per component).
  std::vector<double> axis[3];
  for (int a = 0; a < 3; ++a) {
    axis[a].resize(static_cast<std::size_t>(n[a]));
    for (int i = 0; i < n[a]; ++i) axis[a][static_cast<std::size_t>(i)] = s.lo_m()[a] + s.voxel_m() * (i + 0.5);
  }
  const auto centre = [&](int i, int j, int k) {
    return Vec3(axis[0][static_cast<std::size_t>(i)], axis[1][static_cast<std::size_t>(j)], axis[2][static_cast<std::size_t>(k)]);
  };
  while (!open.empty()) {
    const std::uint64_t top = open.top();
    open.pop();
    if (stats) ++stats->pops;
    const float f = std::bit_cast<float>(static_cast<std::uint32_t>(top >> 32));
    const auto id = static_cast<std::int32_t>(static_cast<std::uint32_t>(top));
    if (id == ig) break;
    const int i = id % nx, j = (id / nx) % n.y(), k = id / nxy;
    const Vec3 c = centre(i, j, k);
    if (f > g[static_cast<std::size_t>(id)] + h(c)) continue;  // stale: its g fell since (the same sum as pushed)
    if (stats) ++stats->expanded;
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          if (!di && !dj && !dk) continue;
          const int a = i + di, b = j + dj, e = k + dk;
          if (a < 0 || b < 0 || e < 0 || a >= n.x() || b >= n.y() || e >= n.z()) continue;
          const auto nb = static_cast<std::int32_t>(s.index(a, b, e));
          const double clr = s.voxel_clearance_m(a, b, e);
          if (clr < c_req && nb != ig) continue;
          const Vec3 cn = centre(a, b, e);
          double& fac = factor[static_cast<std::size_t>(nb)];
          if (std::isnan(fac)) fac = cost_factor(cn, clr);
          const float gn = g[static_cast<std::size_t>(id)] + static_cast<float>((cn - c).norm() * fac);
          if (gn < g[static_cast<std::size_t>(nb)]) {
            g[static_cast<std::size_t>(nb)] = gn;
            parent[static_cast<std::size_t>(nb)] = id;
            open.push(key(gn + h(cn), nb));
          }
        }
  }
  std::int32_t end = ig;
  if (ig != is && parent[static_cast<std::size_t>(ig)] < 0) {
    if (!to_nearest) return {};
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < total; ++v) {
      if (!std::isfinite(g[v])) continue;
      const auto id = static_cast<std::int32_t>(v);
      const double d = (centre(id % nx, (id / nx) % n.y(), id / nxy) - cg).squaredNorm();
      if (d < best) best = d, end = id;
    }
  }
  std::vector<Vec3> path;
  if (end != ig) path.push_back(goal);
  for (std::int32_t id = end; id >= 0; id = parent[static_cast<std::size_t>(id)]) {
    path.push_back(s.centre_m(id % nx, (id / nx) % n.y(), id / nxy));
    if (id == is) break;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

double clearance_cost_factor(const RoutePlan& plan, double clearance_m) {
  const double corridor_m = steering_corridor_m(clearance_m - plan.tool_radius_m, plan.caution_margin_m, plan.width_fraction,
                                                std::max(plan.width_floor_m, 1e-6));
  return 1.0 + plan.reach_speed_m_per_s / std::max(steering_speed_m_per_s(corridor_m, plan.steering_b_s), 1e-9);
}

std::vector<Vec3> plan_route(const PerceivedSpace& space, const Vec3& start, const Vec3& goal, const RoutePlan& plan) {
  if (space.empty() || segment_clear(space, start, goal, plan.min_clearance_m)) return {start, goal};
  // The clearance levels tried, halved up to three times: A* runs at the first one that reaches
  // the goal (a flood tells which; an A* that fails costs as much as one that succeeds).
  std::vector<double> levels{plan.min_clearance_m};
  for (int attempt = 1; attempt < 4; ++attempt) levels.push_back(levels.back() * 0.5);
  const int level = first_reachable_level(space, space.voxel_of(start), space.voxel_of(goal), levels);
  double c = levels[level >= 0 ? static_cast<std::size_t>(level) : levels.size() - 1];  // the clearance the route keeps
  std::vector<Vec3> cells;
  if (level >= 0) cells = voxel_route(space, start, goal, c, plan);
  if (cells.empty()) {
    // A goal beside a surface (the point above a target near the table, in a tight gap) or a
    // start in a corner has less clearance than any level: keep what the ends allow.
    const double tried = c, ends = std::min(space.clearance_m(start), space.clearance_m(goal)) - space.voxel_m();
    c = std::max(plan.floor_clearance_m, ends);
    if (c < tried) cells = voxel_route(space, start, goal, c, plan, true);
  }
  if (cells.empty()) return {start, goal};
  cells.front() = start;
  cells.back() = goal;
  std::vector<double> cell_clearance(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k) cell_clearance[k] = space.clearance_m(cells[k]);
  // Shorten: from each via-point, aim at the farthest cell reachable in a straight line that
  // keeps the clearance of the cells it skips (less half a voxel).
  std::vector<Vec3> route{start};
  std::vector<double> skipped(cells.size());
  std::size_t i = 0;
  while (i + 1 < cells.size()) {
    double m = std::numeric_limits<double>::infinity();  // skipped[j]: least clearance of cells i+1 .. j-1
    for (std::size_t j = i + 1; j < cells.size(); ++j) {
      skipped[j] = m;
      m = std::min(m, cell_clearance[j]);
    }
    std::size_t j = cells.size() - 1;
    while (j > i + 1 && !segment_clear(space, cells[i], cells[j], std::max(c, skipped[j] - 0.5 * space.voxel_m()))) --j;
    route.push_back(cells[j]);
    i = j;
  }
  return route;
}

}  // namespace pcavr::op
