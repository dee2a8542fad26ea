#include "sim/collision_prefilter.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

namespace pcavr::sim {

namespace {

mjfCollision g_original[mjNGEOMTYPES][mjNGEOMTYPES] = {};
std::atomic<long> g_skipped{0}, g_passed{0};
constexpr int kPairs[][2] = {{mjGEOM_SPHERE, mjGEOM_CYLINDER}, {mjGEOM_CAPSULE, mjGEOM_CYLINDER},
                             {mjGEOM_CYLINDER, mjGEOM_CYLINDER}, {mjGEOM_CYLINDER, mjGEOM_BOX}};

struct Geom {
  int type;
  const mjtNum* size;
  const mjtNum* pos;
  const mjtNum* mat;  // row-major: column k is the geom's local axis k in the world frame
  mjtNum axis(int k, int row) const { return mat[3 * row + k]; }
};

Geom geom(const mjModel* m, const mjData* d, int g) {
  return Geom{m->geom_type[g], m->geom_size + 3 * g, d->geom_xpos + 3 * g, d->geom_xmat + 9 * g};
}

// Half the extent of the geom's projection on the unit axis n.
mjtNum half_extent(const Geom& g, const mjtNum n[3]) {
  switch (g.type) {
    case mjGEOM_SPHERE: return g.size[0];
    case mjGEOM_CAPSULE: {  // its axis segment (half length size[1]) grown by the radius
      const mjtNum c = std::abs(g.axis(2, 0) * n[0] + g.axis(2, 1) * n[1] + g.axis(2, 2) * n[2]);
      return g.size[1] * c + g.size[0];
    }
    case mjGEOM_CYLINDER: {
      const mjtNum c = std::abs(g.axis(2, 0) * n[0] + g.axis(2, 1) * n[1] + g.axis(2, 2) * n[2]);
      return g.size[1] * c + g.size[0] * std::sqrt(std::max<mjtNum>(0, 1 - c * c));
    }
    case mjGEOM_BOX: {
      mjtNum e = 0;
      for (int k = 0; k < 3; ++k) e += g.size[k] * std::abs(g.axis(k, 0) * n[0] + g.axis(k, 1) * n[1] + g.axis(k, 2) * n[2]);
      return e;
    }
    default: return INFINITY;  // not handled: never separates
  }
}

// The gap between the projections of a and b on the axis n (normalised here; 0-length: -inf).
mjtNum gap_on(const Geom& a, const Geom& b, mjtNum nx, mjtNum ny, mjtNum nz) {
  const mjtNum len = std::sqrt(nx * nx + ny * ny + nz * nz);
  if (!(len > 1e-12)) return -INFINITY;
  const mjtNum n[3] = {nx / len, ny / len, nz / len};
  const mjtNum dist = std::abs((b.pos[0] - a.pos[0]) * n[0] + (b.pos[1] - a.pos[1]) * n[1] + (b.pos[2] - a.pos[2]) * n[2]);
  return dist - half_extent(a, n) - half_extent(b, n);
}

// The axes in the order tried: the centre line (it separates most pairs), then each box's face
// normals and each cylinder's or capsule's axis. Stops at the first whose gap exceeds `enough`; returns the
// largest gap seen.
mjtNum gap(const Geom& a, const Geom& b, mjtNum enough = INFINITY) {
  mjtNum best = gap_on(a, b, b.pos[0] - a.pos[0], b.pos[1] - a.pos[1], b.pos[2] - a.pos[2]);
  for (const Geom* g : {&a, &b}) {
    if (best > enough) return best;
    if (g->type == mjGEOM_BOX) {
      for (int k = 0; k < 3 && best <= enough; ++k) best = std::max(best, gap_on(a, b, g->axis(k, 0), g->axis(k, 1), g->axis(k, 2)));
    } else if (g->type == mjGEOM_CYLINDER || g->type == mjGEOM_CAPSULE) {
      best = std::max(best, gap_on(a, b, g->axis(2, 0), g->axis(2, 1), g->axis(2, 2)));
    }
  }
  return best;
}

int prefiltered(const mjModel* m, const mjData* d, mjContact* con, int g1, int g2, mjtNum margin) {
  const Geom a = geom(m, d, g1), b = geom(m, d, g2);
  const mjtNum enough = margin + kPrefilterSlack_m;
  if (gap(a, b, enough) > enough) {
    g_skipped.fetch_add(1, std::memory_order_relaxed);
    return 0;
  }
  g_passed.fetch_add(1, std::memory_order_relaxed);
  return g_original[a.type][b.type](m, d, con, g1, g2, margin);
}

}  // namespace

double prefilter_gap_m(const mjModel* m, const mjData* d, int g1, int g2) { return gap(geom(m, d, g1), geom(m, d, g2)); }

void install_collision_prefilter() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (const auto& p : kPairs) {
      mjfCollision& f = mjCOLLISIONFUNC[p[0]][p[1]];
      if (!f || f == prefiltered) continue;
      g_original[p[0]][p[1]] = f;
      f = prefiltered;
    }
  });
}

void set_collision_prefilter(bool on) {
  install_collision_prefilter();
  for (const auto& p : kPairs) {
    if (!g_original[p[0]][p[1]]) continue;
    mjCOLLISIONFUNC[p[0]][p[1]] = on ? prefiltered : g_original[p[0]][p[1]];
  }
}

PrefilterCounts prefilter_counts() { return {g_skipped.load(), g_passed.load()}; }

}  // namespace pcavr::sim
