// Seen free space against analytic scenes: a camera at the origin (camera frame = cloud frame,
// z forward) looks at a wall at 1 m with a rectangular hole, a plate in front of it whose shadow
// the camera cannot see, and a thin wall. Oracles: the brute-force distance from the proxy to
// every pixel's unseen half-line, and the depth behind the measured surface along the proxy's ray.
#include <gtest/gtest.h>

#include <random>

#include "haptics/engine.hpp"

namespace pcavr::haptics {
namespace {

constexpr double kRc = 0.011;  // default tool radius + clearance

struct Scene {
  cloud::DepthView view;
  cloud::PointCloud cloud;
};

// A wall at z = 1 m; a plate (z = plate_z, |x| <= plate_hx, |y| <= plate_hy) in front of it; a hole
// in the wall's reading for |x - hole_x| <= hole_half, |y| <= hole_half (where the plate does not cover it).
constexpr double kNone = -1;
Scene make_scene(int W, int H, double plate_z, double plate_hx, double plate_hy, double hole_x, double hole_half) {
  Scene s;
  s.view.K = {W, H, 0.82 * W, 0.82 * W, (W - 1) / 2.0, (H - 1) / 2.0};
  s.view.range_m.assign(static_cast<std::size_t>(W) * H, cloud::DepthView::kHole);
  s.view.label.assign(s.view.range_m.size(), cloud::kLabelNone);
  s.cloud.frame = "camera";
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const Vec3 ray((u - s.view.K.cx_px) / s.view.K.fx_px, (v - s.view.K.cy_px) / s.view.K.fy_px, 1.0);
      double z = 1.0;
      const Vec3 on_plate = ray * plate_z;
      if (std::abs(on_plate.x()) <= plate_hx && std::abs(on_plate.y()) <= plate_hy) z = plate_z;
      const Vec3 p = ray * z;
      if (z == 1.0 && std::abs(p.x() - hole_x) <= hole_half && std::abs(p.y()) <= hole_half) continue;  // no reading
      s.view.range_m[s.view.pixel(u, v)] = static_cast<float>(p.norm());
      s.cloud.p_m.push_back(p.cast<float>());
    }
  return s;
}

// Brute force: distance from q to the nearest unseen half-line of any pixel.
double distance_to_unseen(const cloud::DepthView& view, const Vec3& q) {
  double best = 1e300;
  for (int v = 0; v < view.K.height; ++v)
    for (int u = 0; u < view.K.width; ++u) {
      const Vec3 dir = Vec3((u - view.K.cx_px) / view.K.fx_px, (v - view.K.cy_px) / view.K.fy_px, 1.0).normalized();
      const HalfLine h{static_cast<double>(view.range_m[view.pixel(u, v)]) * dir, dir};
      best = std::min(best, (q - closest_on_half_line(h, q)).norm());
    }
  return best;
}

HapticsSettings settings(SeenFreeMode mode) {
  HapticsSettings s;
  s.guidance.method = GuidanceMethod::kNone;
  s.regional.seen_free_space.mode = mode;
  return s;
}

// Drives the HIP from `from` to `to` in steps of step_m; returns the largest depth the proxy ever
// reached behind the measured surface along its ray and the smallest brute-force clearance.
struct PathResult {
  double max_behind_m = -1e300, min_clearance_m = 1e300;
  Vec3 proxy_m = Vec3::Zero();
};
PathResult drive(const ConstraintModel& model, const Scene& sc, const Vec3& from, const Vec3& to, double step_m,
                 bool brute_force_every_tick = true) {
  ConstraintState st;
  TickOutput out;
  PathResult r;
  const int n = std::max(1, static_cast<int>(std::ceil((to - from).norm() / step_m)));
  for (int i = 0; i <= n + 20; ++i) {  // 20 ticks resting at the end
    const Vec3 hip = from + (std::min(i, n) / static_cast<double>(n)) * (to - from);
    tick(model, st, hip, out);
    r.max_behind_m = std::max(r.max_behind_m, behind_measured_m(sc.view, out.proxy_m));
    // The brute force on every 4th tick and the last (it costs a whole image each).
    if ((brute_force_every_tick && i % 4 == 0) || i == n + 20) r.min_clearance_m = std::min(r.min_clearance_m, distance_to_unseen(sc.view, out.proxy_m));
  }
  r.proxy_m = out.proxy_m;
  return r;
}

TEST(HalfLineImpact, EqualsDenseSamplingOfTheDistance) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const HalfLine h{Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng)).normalized()};
    const Vec3 p0(u(rng), u(rng), u(rng)), d(4 * u(rng), 4 * u(rng), 4 * u(rng));
    const double r = 0.011;
    if ((p0 - closest_on_half_line(h, p0)).norm() <= r) continue;  // starts inside: not this test
    double want = 2.0;
    const int N = 20000;
    for (int k = 0; k <= N; ++k) {
      const Vec3 c = p0 + (k / static_cast<double>(N)) * d;
      if ((c - closest_on_half_line(h, c)).norm() <= r) {
        want = k / static_cast<double>(N);
        break;
      }
    }
    const double t = half_line_impact(h, p0, d, r);
    ASSERT_EQ(t > 1.0, want > 1.0) << i;
    if (t > 1.0) continue;
    ++hits;
    EXPECT_NEAR(t, want, 1.0 / N + 1e-12) << i;
  }
  EXPECT_GT(hits, 100);
}

TEST(SeenFreeSpace, ProxyNeverEntersAHoleOrTheSpaceBehindItAtAnyStepSize) {
  // A 6 cm hole in the wall at 1 m, no plate: without seen free space the tool passes through it.
  const Scene sc = make_scene(320, 240, 0.5, kNone, kNone, 0.1, 0.03);
  ConstraintModel points(settings(SeenFreeMode::kOff)), seen(settings(SeenFreeMode::kDepthMap));
  points.update_cloud(sc.cloud, {}, &sc.view);
  seen.update_cloud(sc.cloud, {}, &sc.view);
  const Vec3 from(0, 0, 0.6), to(0.15, 0, 1.2);  // through the hole's centre at z = 1
  EXPECT_GT(drive(points, sc, from, to, 0.001, false).proxy_m.z(), 1.05);  // through the hole
  for (double step : {0.0002, 0.001, 0.005}) {
    const PathResult r = drive(seen, sc, from, to, step);
    EXPECT_GE(r.min_clearance_m, kRc - 1e-5) << step;
    EXPECT_LT(r.proxy_m.z(), 1.0) << step;
  }
}

TEST(SeenFreeSpace, TheShadowBehindAPlateIsForbiddenAndTheProxySlidesAlongIt) {
  // A 10 cm plate at 0.7 m in front of the wall: its shadow (behind it, up to the wall) is unseen.
  const Scene sc = make_scene(320, 240, 0.7, 0.05, 0.05, 0.5, kNone);
  ConstraintModel points(settings(SeenFreeMode::kOff)), seen(settings(SeenFreeMode::kDepthMap));
  points.update_cloud(sc.cloud, {}, &sc.view);
  seen.update_cloud(sc.cloud, {}, &sc.view);
  // From beside the plate into the middle of its shadow, parallel to the wall.
  const Vec3 from(0.12, 0, 0.85), to(0, 0, 0.85);
  EXPECT_LT(drive(points, sc, from, to, 0.001, false).proxy_m.x(), 0.01);  // points alone: behind the plate
  for (double step : {0.0002, 0.001, 0.005}) {
    const PathResult r = drive(seen, sc, from, to, step);
    EXPECT_GE(r.min_clearance_m, kRc - 1e-5) << step;
    EXPECT_LE(r.max_behind_m, 0.0) << step;
    // Held at the shadow's edge (the ray through the plate's edge, x = 0.05 z / 0.7), within the
    // pixel that ray passes through.
    const double edge_x = 0.05 * r.proxy_m.z() / 0.7, pixel_m = r.proxy_m.z() / sc.view.K.fx_px;
    EXPECT_NEAR(r.proxy_m.x(), edge_x + kRc * std::hypot(1.0, 0.05 / 0.7) - pixel_m / 2, pixel_m / 2 + 1e-4) << step;
  }
  // Sliding: the HIP moves deep in the shadow towards the camera; the proxy follows along the
  // shadow's boundary (its z follows the HIP's) and stays out.
  ConstraintState st;
  TickOutput out;
  for (int i = 0; i <= 300; ++i) {
    const double t = i / 300.0;
    tick(seen, st, Vec3(0.2 * (1 - std::min(1.0, 5 * t)), 0, 0.9 - 0.15 * t), out);
    ASSERT_GE(distance_to_unseen(sc.view, out.proxy_m), kRc - 1e-5) << i;
  }
  // On the boundary (the slanted plane of the plate's edge rays) near the HIP's depth.
  EXPECT_NEAR(out.proxy_m.z(), 0.75, 0.006);
  EXPECT_NEAR(out.proxy_m.x(), 0.05 * out.proxy_m.z() / 0.7 + kRc, out.proxy_m.z() / sc.view.K.fx_px + 1e-3);
  EXPECT_TRUE(out.unseen_contact);
}

TEST(SeenFreeSpace, AThinWallsShadowStopsTheToolAtLargeSteps) {
  // A strip 4 mm wide at 0.7 m (one or two pixel columns) casts a thin wedge of shadow.
  const Scene sc = make_scene(320, 240, 0.7, 0.002, 0.05, 0.5, kNone);
  ConstraintModel points(settings(SeenFreeMode::kOff)), seen(settings(SeenFreeMode::kDepthMap));
  points.update_cloud(sc.cloud, {}, &sc.view);
  seen.update_cloud(sc.cloud, {}, &sc.view);
  const Vec3 from(0.05, 0, 0.85), to(-0.05, 0, 0.85);
  EXPECT_LT(drive(points, sc, from, to, 0.005, false).proxy_m.x(), -0.04);  // points alone: straight through
  for (double step : {0.0002, 0.001, 0.005}) {
    const PathResult r = drive(seen, sc, from, to, step);
    EXPECT_GE(r.min_clearance_m, kRc - 1e-5) << step;
    EXPECT_GT(r.proxy_m.x(), 0.0) << step;  // never crossed the wedge
  }
}

TEST(SeenFreeSpace, AShadowThatMovesIntoTheRestingToolPushesTheProxyOut) {
  const Scene before = make_scene(240, 180, 0.7, 0.05, 0.05, 0.5, kNone);
  const Scene after = make_scene(240, 180, 0.7, 0.08, 0.08, 0.5, kNone);  // the plate grew over the tool
  ConstraintModel model(settings(SeenFreeMode::kDepthMap));
  model.update_cloud(before.cloud, {}, &before.view);
  ConstraintState st;
  TickOutput out;
  const Vec3 hip(0.09, 0, 0.85);  // in free space beside the small plate's shadow
  for (int i = 0; i < 5; ++i) tick(model, st, hip, out);
  ASSERT_NEAR((out.proxy_m - hip).norm(), 0.0, 1e-9);
  model.update_cloud(after.cloud, {}, &after.view);
  tick(model, st, hip, out);
  EXPECT_GE(distance_to_unseen(after.view, out.proxy_m), kRc - 1e-5);
  EXPECT_EQ(st.depenetrations, 1u);
  EXPECT_TRUE(out.in_contact);
  EXPECT_GT(out.f_regional_N.x(), 0.0);  // pushed out of the shadow, away from its axis
}

TEST(SeenFreeSpace, RandomPathsNeverStepBehindTheMeasuredSurface) {
  const Scene sc = make_scene(160, 120, 0.75, 0.06, 0.06, -0.15, 0.04);
  ConstraintModel model(settings(SeenFreeMode::kDepthMap));
  model.update_cloud(sc.cloud, {}, &sc.view);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(-0.25, 0.25), uz(0.55, 1.1), step(0.0002, 0.005);
  double worst_behind = -1e300, worst_clearance = 1e300;
  for (int path = 0; path < 10000; ++path) {
    ConstraintState st;
    TickOutput out;
    Vec3 hip(ux(rng), ux(rng), 0.5);  // start in seen-free space in front of everything
    const Vec3 goal(ux(rng), ux(rng), uz(rng));
    const double s = step(rng);
    // Not in the hole's rays (x in [-0.19, -0.11] m at 1 m: [-0.095, -0.055] m at 0.5 m, plus the tool).
    if (hip.x() > -0.11 && hip.x() < -0.04 && std::abs(hip.y()) < 0.035) continue;
    for (int i = 0; i < 40; ++i) {
      const Vec3 to_goal = goal - hip;
      hip += to_goal.norm() > s ? Vec3(s * to_goal.normalized()) : to_goal;
      tick(model, st, hip, out);
      worst_behind = std::max(worst_behind, behind_measured_m(sc.view, out.proxy_m));
    }
    worst_clearance = std::min(worst_clearance, distance_to_unseen(sc.view, out.proxy_m));
  }
  EXPECT_LE(worst_behind, 0.0005);
  EXPECT_GE(worst_clearance, kRc - 1e-5);
}

TEST(SeenFreeSpace, StartsThatAreCloudPointsAreLeftToThePointConstraint) {
  // Every reading of the scene is a point of its cloud. Marked so, the seen free space leaves the
  // surfaces the camera faces to the points: sliding over the plate's face and the wall gives
  // exactly the points' route, and random paths still never enter unseen space.
  Scene sc = make_scene(200, 150, 0.75, 0.06, 0.06, -0.15, 0.04);
  sc.view.in_cloud.assign(sc.view.range_m.size(), 0);
  for (std::size_t i = 0; i < sc.view.range_m.size(); ++i) sc.view.in_cloud[i] = sc.view.range_m[i] > 0;
  ConstraintModel points(settings(SeenFreeMode::kOff)), seen(settings(SeenFreeMode::kDepthMap));
  points.update_cloud(sc.cloud, {}, &sc.view);
  seen.update_cloud(sc.cloud, {}, &sc.view);
  for (const auto& [from, to] : {std::pair{Vec3(-0.03, -0.03, 0.7), Vec3(0.03, 0.02, 0.76)},    // over the plate's face
                                 std::pair{Vec3(0.15, 0.1, 0.9), Vec3(0.2, -0.05, 1.02)}}) {   // over the wall
    ConstraintState sp, ss;
    TickOutput op, os;
    for (int i = 0; i <= 400; ++i) {
      const Vec3 hip = from + (std::min(i, 300) / 300.0) * (to - from);
      tick(points, sp, hip, op);
      tick(seen, ss, hip, os);
      ASSERT_EQ(op.proxy_m, os.proxy_m) << i;
    }
    EXPECT_TRUE(os.in_contact);
  }
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ux(-0.2, 0.2), uz(0.6, 1.05);
  double worst_clearance = 1e300;
  for (int path = 0; path < 300; ++path) {
    ConstraintState st;
    TickOutput out;
    const Vec3 from(ux(rng), ux(rng), 0.5), to(ux(rng), ux(rng), uz(rng));
    if (from.x() > -0.11 && from.x() < -0.04 && std::abs(from.y()) < 0.035) continue;  // in the hole's rays
    for (int i = 0; i <= 100; ++i) {
      tick(seen, st, from + (i / 100.0) * (to - from), out);
      if (i % 10 == 0) worst_clearance = std::min(worst_clearance, distance_to_unseen(sc.view, out.proxy_m));
    }
  }
  EXPECT_GE(worst_clearance, kRc - 1e-5);
}

TEST(SeenFreeSpace, SupportColumnsNeedACamerasCloudInTheBaseFrame) {
  cloud::PointCloud c;
  c.p_m.emplace_back(0.f, 0.f, 0.1f);
  c.label.push_back(1);
  ConstraintModel no_camera(settings(SeenFreeMode::kSupport));
  no_camera.update_cloud(c);
  EXPECT_FALSE(no_camera.unseen().active());
}

TEST(SeenFreeSpace, SupportColumnsCloseTheSpaceUnderASeenPoint) {
  // A z-up cloud: one floating patch of object points at z = 0.1 over the origin; its columns go down.
  cloud::PointCloud c;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j) {
      c.p_m.emplace_back(0.002f * i, 0.002f * j, 0.1f);
      c.label.push_back(1);
    }
  // A camera's view whose pixels impose nothing themselves (the support mode needs a camera).
  cloud::DepthView view;
  view.K = {4, 3, 2, 2, 1.5, 1};
  view.range_m.assign(12, cloud::DepthView::kUnconstrained);
  view.label.assign(12, cloud::kLabelNone);
  ConstraintModel model(settings(SeenFreeMode::kSupport));
  model.update_cloud(c, {}, &view);
  ASSERT_TRUE(model.unseen().uses_support());
  ConstraintState st;
  TickOutput out;
  for (int i = 0; i <= 100; ++i) tick(model, st, Vec3(0.05 - 0.001 * i, 0, 0.05), out);  // under the patch, sideways
  EXPECT_NEAR(out.proxy_m.x(), 0.010 + kRc, 3e-4);  // + slide_lift_m
  EXPECT_TRUE(out.unseen_contact);
}

}  // namespace
}  // namespace pcavr::haptics
