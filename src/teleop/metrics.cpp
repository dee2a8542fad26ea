#include "teleop/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace pcavr::teleop {

MetricsState make_metrics_state(const Vec3& start_m) {
  MetricsState s;
  s.prev_ree_m = s.prev_slave_target_m = start_m;
  return s;
}

void metrics_step(MetricsState& s, const MetricsInput& in) {
  RunMetrics& mt = s.m;
  mt.path_length_m += (in.ree_m - s.prev_ree_m).norm();
  // ree was read before this tick's step: it answers the target given last tick.
  mt.max_tracking_error_m = std::max(mt.max_tracking_error_m, (in.ree_m - s.prev_slave_target_m).norm());
  mt.max_slave_lag_m = std::max(mt.max_slave_lag_m, (in.ree_m - in.proxy_m).norm());
  s.prev_slave_target_m = in.slave_target_m;
  s.prev_ree_m = in.ree_m;
  mt.max_force_N = std::max(mt.max_force_N, in.f_device_N.norm());
  // The guidance the device stage rendered: the total minus the regional force would charge the
  // clamp's share of a hard contact to the guidance.
  if (s.ticks > 0 && !in.rendering_contact) s.jitter_sq_N2 += (in.guidance_N - s.prev_guidance_N).squaredNorm();
  s.prev_guidance_N = in.guidance_N;
  ++s.ticks;
}

std::vector<sim::CollisionEvent> finish_metrics(MetricsState& s, const std::vector<sim::CollisionEvent>& events,
                                                const std::string& target_body) {
  RunMetrics& mt = s.m;
  mt.guidance_jitter_N = s.ticks > 1 ? std::sqrt(s.jitter_sq_N2 / static_cast<double>(s.ticks - 1)) : 0.0;
  // The papers' constraints protect the tool (the REE); contacts of the other links are
  // reported apart.
  std::vector<sim::CollisionEvent> kept;
  for (const auto& e : events) {
    if (e.env_body == target_body) continue;
    kept.push_back(e);
    const bool tool = std::find(e.arm_bodies.begin(), e.arm_bodies.end(), "tool_link") != e.arm_bodies.end();
    const bool other = std::any_of(e.arm_bodies.begin(), e.arm_bodies.end(), [](const std::string& b) { return b != "tool_link"; });
    if (tool) {
      ++mt.collisions;
      mt.max_penetration_m = std::max(mt.max_penetration_m, e.peak_penetration_m);
    }
    if (other) ++mt.link_collisions;
  }
  return kept;
}

}  // namespace pcavr::teleop
