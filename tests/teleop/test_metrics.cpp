// Metrics stage against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "teleop/metrics.hpp"

namespace pcavr::teleop {
namespace {

MetricsInput at(const Vec3& ree, const Vec3& guidance, bool rendering = false) {
  MetricsInput in;
  in.ree_m = ree;
  in.proxy_m = ree + Vec3(0, 0, 0.01);
  in.slave_target_m = ree + Vec3(0.002, 0, 0);
  in.f_device_N = guidance;
  in.guidance_N = guidance;
  in.rendering_contact = rendering;
  return in;
}

TEST(MetricsStep, PathTrackingLagForceAndJitterAreTheirDefinitions) {
  MetricsState s = make_metrics_state(Vec3::Zero());
  metrics_step(s, at(Vec3(0.003, 0, 0), Vec3(0, 0, 1.0)));
  metrics_step(s, at(Vec3(0.003, 0.004, 0), Vec3(0, 0, 1.5)));
  metrics_step(s, at(Vec3(0.003, 0.004, 0), Vec3(0, 0, 1.2)));
  EXPECT_NEAR(s.m.path_length_m, 0.003 + 0.004, 1e-15);
  // Tracking: ree against the target given the tick before (ree + 2 mm along x then).
  EXPECT_NEAR(s.m.max_tracking_error_m, std::hypot(0.002, 0.004), 1e-15);
  EXPECT_NEAR(s.m.max_slave_lag_m, 0.01, 1e-15);
  EXPECT_DOUBLE_EQ(s.m.max_force_N, 1.5);
  finish_metrics(s, {}, "target_T1");
  // rms of the per-tick guidance change over the ticks after the first: 0.5 and 0.3 N.
  EXPECT_NEAR(s.m.guidance_jitter_N, std::sqrt((0.25 + 0.09) / 2), 1e-12);
}

TEST(MetricsStep, RenderedContactTicksDoNotCountAsGuidanceJitter) {
  MetricsState s = make_metrics_state(Vec3::Zero());
  metrics_step(s, at(Vec3::Zero(), Vec3(0, 0, 0)));
  metrics_step(s, at(Vec3::Zero(), Vec3(0, 0, 2.0), true));
  finish_metrics(s, {}, "plate");
  EXPECT_EQ(s.m.guidance_jitter_N, 0.0);
}

TEST(MetricsFinish, ToolEventsAreCollisionsOtherLinksApartTheTargetExcluded) {
  MetricsState s = make_metrics_state(Vec3::Zero());
  sim::CollisionEvent tool{"obstacle_red", {"tool_link"}, 1.0, 1.1, 0.002, 5.0, false};
  sim::CollisionEvent wrist{"obstacle_blue", {"arm_7_link"}, 2.0, 2.1, 0.004, 3.0, false};
  sim::CollisionEvent both{"table", {"tool_link", "arm_6_link"}, 3.0, 3.1, 0.001, 1.0, false};
  sim::CollisionEvent target{"target_T1", {"tool_link"}, 4.0, 4.5, 0.009, 2.0, false};
  const auto kept = finish_metrics(s, {tool, wrist, both, target}, "target_T1");
  EXPECT_EQ(kept.size(), 3u);
  EXPECT_EQ(s.m.collisions, 2);
  EXPECT_EQ(s.m.link_collisions, 2);
  EXPECT_DOUBLE_EQ(s.m.max_penetration_m, 0.002);  // of the tool's events only
}

}  // namespace
}  // namespace pcavr::teleop
