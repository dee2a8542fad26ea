#include "sim/contact_free_steps.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "sim/collision_prefilter.hpp"
#include "sim/world.hpp"

namespace pcavr::sim {

namespace {

static_assert(kArmDof == 7, "contact_free_steps.hpp keeps one entry per arm joint");

std::atomic<bool> g_on{true};

constexpr double kBudgetCap_m = 0.05;  // farther than this nothing needs an exact bound
constexpr int kShortBudgetSteps = 4;   // a budget gone within this many steps is not worth retaking...
constexpr int kWaitSteps = 16;         // ...for this many steps (the arm is at or near a contact)

bool collidable(const mjModel* m, int g) { return m->geom_contype[g] || m->geom_conaffinity[g]; }
bool bitmask_passes(const mjModel* m, int a, int b) {
  return (m->geom_contype[a] & m->geom_conaffinity[b]) || (m->geom_contype[b] & m->geom_conaffinity[a]);
}
bool prefilter_type(int t) { return t == mjGEOM_SPHERE || t == mjGEOM_CAPSULE || t == mjGEOM_CYLINDER || t == mjGEOM_BOX; }

// Whether body b is `ancestor` or below it.
bool below(const mjModel* m, int b, int ancestor) {
  for (; b > 0; b = m->body_parentid[b])
    if (b == ancestor) return true;
  return ancestor == 0;
}

// MuJoCo's own filters for two moving geoms: different welds, not parent and child (unless
// disabled), the bitmasks.
bool mujoco_pairs(const mjModel* m, int a, int b) {
  const int wa = m->body_weldid[m->geom_bodyid[a]], wb = m->body_weldid[m->geom_bodyid[b]];
  if (wa == wb || !bitmask_passes(m, a, b)) return false;
  const bool filterparent = !(m->opt.disableflags & mjDSBL_FILTERPARENT);
  const int pa = m->body_weldid[m->body_parentid[wa]], pb = m->body_weldid[m->body_parentid[wb]];
  return !(filterparent && wa && wb && (wa == pb || wb == pa));
}

// The gap between the bounding spheres of geoms a and e (neither a plane) at d's poses (m).
double sphere_gap_m(const mjModel* m, const mjData* d, int a, int e) {
  const mjtNum* ca = d->geom_xpos + 3 * a;
  const mjtNum* ce = d->geom_xpos + 3 * e;
  const double dx = ca[0] - ce[0], dy = ca[1] - ce[1], dz = ca[2] - ce[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz) - m->geom_rbound[a] - m->geom_rbound[e];
}

// A lower bound on the distance between arm geom a and geom e at d's poses (m; may be negative).
double distance_bound_m(const mjModel* m, const mjData* d, int a, int e) {
  if (m->geom_type[e] == mjGEOM_PLANE) {  // its half-space, normal along the plane's z axis
    const mjtNum* ca = d->geom_xpos + 3 * a;
    const mjtNum* ce = d->geom_xpos + 3 * e;
    const mjtNum* r = d->geom_xmat + 9 * e;
    return r[2] * (ca[0] - ce[0]) + r[5] * (ca[1] - ce[1]) + r[8] * (ca[2] - ce[2]) - m->geom_rbound[a];
  }
  if (prefilter_type(m->geom_type[a]) && prefilter_type(m->geom_type[e])) return prefilter_gap_m(m, d, a, e);
  return sphere_gap_m(m, d, a, e);
}

}  // namespace

void set_contact_free_steps(bool on) { g_on.store(on); }
bool contact_free_steps_on() { return g_on.load(); }

ContactFreeSteps::ContactFreeSteps(const mjModel* m, const ArmIndex& arm) {
  if (m->nmocap > 0 || m->npair > 0) return;
  for (int i = 0; i < kArmDof; ++i) {
    if (m->jnt_type[arm.joint[i]] != mjJNT_HINGE) return;
    qpos_adr_[static_cast<std::size_t>(i)] = arm.qpos_adr[i];
    joint_[static_cast<std::size_t>(i)] = arm.joint[i];
  }
  std::vector<int> moving, still;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!collidable(m, g)) continue;
    const int body = m->geom_bodyid[g];
    if (m->body_weldid[body] == 0) {
      still.push_back(g);
      continue;
    }
    if (!arm.is_arm_body[static_cast<std::size_t>(body)]) return;  // something else moves
    // Only the arm's joints may move it.
    for (int b = body; b > 0; b = m->body_parentid[b])
      for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j)
        if (std::find(arm.joint.begin(), arm.joint.end(), j) == arm.joint.end()) return;
    moving.push_back(g);
  }
  for (std::size_t i = 0; i < moving.size(); ++i)
    for (std::size_t k = i + 1; k < moving.size(); ++k)
      if (mujoco_pairs(m, moving[i], moving[k])) return;  // two moving geoms that may collide
  for (const int g : moving) {
    ArmGeom a;
    a.geom = g;
    for (const int e : still)
      if (bitmask_passes(m, g, e)) a.others.push_back(e);
    geoms_.push_back(std::move(a));
  }
  enabled_ = !geoms_.empty();
}

bool ContactFreeSteps::before_step(const mjModel* m, const mjData* d) {
  if (!enabled_ || !has_budget_ || !contact_free_steps_on() || (m->opt.enableflags & mjENBL_OVERRIDE)) return false;
  std::array<double, kArmDof> dq{};
  for (std::size_t j = 0; j < dq.size(); ++j) dq[j] = std::abs(d->qpos[qpos_adr_[j]] - q_ref_rad_[j]);
  for (const ArmGeom& a : geoms_) {
    double moved_m = 0.0;
    for (std::size_t j = 0; j < dq.size(); ++j) moved_m += dq[j] * a.reach_m[j];
    if (!(moved_m < a.budget_m)) {
      has_budget_ = false;
      if (steps_since_budget_ < kShortBudgetSteps) wait_steps_ = kWaitSteps;
      return false;
    }
  }
  ++steps_since_budget_;
  ++skipped_;
  return true;
}

void ContactFreeSteps::after_detection(const mjModel* m, const mjData* d) {
  if (!enabled_) return;
  if (wait_steps_ > 0) {
    --wait_steps_;
    return;
  }
  if (!reach_known_) take_reaches(m, d);
  for (std::size_t j = 0; j < q_ref_rad_.size(); ++j) q_ref_rad_[j] = d->qpos[qpos_adr_[j]];
  for (ArmGeom& a : geoms_) {
    double budget = kBudgetCap_m;
    for (const int e : a.others) {
      const double margin = std::max(m->geom_margin[a.geom], m->geom_margin[e]);
      // The bounding spheres first: cheap, and often enough.
      if (m->geom_type[e] != mjGEOM_PLANE && sphere_gap_m(m, d, a.geom, e) - margin >= budget) continue;
      budget = std::min(budget, distance_bound_m(m, d, a.geom, e) - margin);
    }
    a.budget_m = budget - kContactFreeSlack_m;
  }
  has_budget_ = true;
  steps_since_budget_ = 0;
}

void ContactFreeSteps::take_reaches(const mjModel* m, const mjData* d) {
  // The chain from each joint's anchor to the geom: the anchors are fixed in one another's bodies,
  // so the links' lengths and the last anchor's distance to the geom's centre do not change.
  for (ArmGeom& a : geoms_) {
    const int body = m->geom_bodyid[a.geom];
    const mjtNum* next = d->geom_xpos + 3 * a.geom;
    double chain_m = m->geom_rbound[a.geom];
    for (int i = kArmDof - 1; i >= 0; --i) {
      const int j = joint_[static_cast<std::size_t>(i)];
      if (!below(m, body, m->jnt_bodyid[j])) continue;  // this joint does not move it
      const mjtNum* anchor = d->xanchor + 3 * j;
      chain_m += std::sqrt((next[0] - anchor[0]) * (next[0] - anchor[0]) + (next[1] - anchor[1]) * (next[1] - anchor[1]) +
                           (next[2] - anchor[2]) * (next[2] - anchor[2]));
      a.reach_m[static_cast<std::size_t>(i)] = chain_m;
      next = anchor;
    }
  }
  reach_known_ = true;
}

}  // namespace pcavr::sim
