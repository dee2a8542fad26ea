#include "sim/contact_monitor.hpp"

#include <algorithm>

namespace pcavr::sim {

namespace {

// The environment body of an arm/environment contact, with the arm body; -1 if not such a pair.
int env_body_of(const mjModel* m, const ArmIndex& arm, const mjContact& c, int* arm_body) {
  const int b1 = m->geom_bodyid[c.geom1];
  const int b2 = m->geom_bodyid[c.geom2];
  const bool a1 = arm.is_arm_body[static_cast<std::size_t>(b1)];
  const bool a2 = arm.is_arm_body[static_cast<std::size_t>(b2)];
  if (a1 == a2) return -1;
  *arm_body = a1 ? b1 : b2;
  return a1 ? b2 : b1;
}

}  // namespace

ContactMonitor::ContactMonitor(const World& world, ContactMonitorSettings s) : s_(s) {
  const auto n = static_cast<std::size_t>(world.model()->nbody);
  open_event_.assign(n, -1);
  touching_.assign(n, false);
  force_scratch_.assign(n, 0.0);
  depth_scratch_.assign(n, 0.0);
  arm_bodies_scratch_.assign(n, {});
}

void ContactMonitor::update(const World& world) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  std::fill(touching_.begin(), touching_.end(), false);
  std::fill(force_scratch_.begin(), force_scratch_.end(), 0.0);
  std::fill(depth_scratch_.begin(), depth_scratch_.end(), 0.0);
  for (auto& v : arm_bodies_scratch_) v.clear();
  touching_any_ = false;

  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    int arm_body = -1;
    const int env = env_body_of(m, world.arm(), c, &arm_body);
    if (env < 0 || -c.dist <= s_.min_penetration_m) continue;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    const auto e = static_cast<std::size_t>(env);
    touching_[e] = true;
    touching_any_ = true;
    force_scratch_[e] += f[0];
    depth_scratch_[e] = std::max(depth_scratch_[e], -c.dist);
    auto& arms = arm_bodies_scratch_[e];
    if (std::find(arms.begin(), arms.end(), arm_body) == arms.end()) arms.push_back(arm_body);
  }

  const double t = d->time;
  for (std::size_t b = 0; b < touching_.size(); ++b) {
    int& idx = open_event_[b];
    if (touching_[b]) {
      if (idx < 0) {
        CollisionEvent ev;
        ev.env_body = world.body_name(static_cast<int>(b));
        ev.start_s = t;
        events_.push_back(ev);
        idx = static_cast<int>(events_.size()) - 1;
      }
      CollisionEvent& ev = events_[static_cast<std::size_t>(idx)];
      ev.end_s = t;
      ev.peak_penetration_m = std::max(ev.peak_penetration_m, depth_scratch_[b]);
      ev.peak_normal_force_N = std::max(ev.peak_normal_force_N, force_scratch_[b]);
      for (int ab : arm_bodies_scratch_[b]) {
        const std::string name = world.body_name(ab);
        if (std::find(ev.arm_bodies.begin(), ev.arm_bodies.end(), name) == ev.arm_bodies.end()) ev.arm_bodies.push_back(name);
      }
    } else if (idx >= 0 && t - events_[static_cast<std::size_t>(idx)].end_s >= s_.release_s) {
      events_[static_cast<std::size_t>(idx)].open = false;
      idx = -1;
    }
  }
}

double arm_contact_normal_force_N(const World& world, int env_body) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  double sum = 0;
  for (int i = 0; i < d->ncon; ++i) {
    int arm_body = -1;
    if (env_body_of(m, world.arm(), d->contact[i], &arm_body) != env_body) continue;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    sum += f[0];
  }
  return sum;
}

Vec3 arm_contact_force_base_N(const World& world, int env_body) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  Vec3 sum = Vec3::Zero();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    int arm_body = -1;
    if (env_body_of(m, world.arm(), c, &arm_body) != env_body) continue;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    // Contact frame rows: normal (from geom1 to geom2), then the tangents; the force acts on geom2.
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> frame(c.frame);
    const Vec3 on_geom2 = frame.transpose() * Vec3(f[0], f[1], f[2]);
    sum += (m->geom_bodyid[c.geom2] == arm_body) ? on_geom2 : Vec3(-on_geom2);
  }
  return sum;
}

}  // namespace pcavr::sim
