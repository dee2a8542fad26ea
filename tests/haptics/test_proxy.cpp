// Regional constraint: the god-object proxy keeps the whole tool sphere outside the cloud.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "haptics/engine.hpp"
#include "haptics/procedural_cloud.hpp"

namespace pcavr::haptics {
namespace {

HapticsSettings regional_only() {
  HapticsSettings s;
  s.guidance.method = GuidanceMethod::kNone;
  return s;
}

using Sdf = std::function<double(const Vec3&)>;

struct Shape {
  const char* name;
  cloud::PointCloud cloud;
  Sdf sdf;        // true surface, metres (negative inside)
  Vec3 centre;    // paths aim through here
  double reach;   // start points lie within this distance of the centre
};

std::vector<Shape> shapes() {
  std::vector<Shape> out;
  out.push_back({"plane", testing::plane_cloud(0.003, 0.12), [](const Vec3& p) { return p.z(); }, Vec3(0, 0, 0), 0.06});
  const Vec3 lo(-0.04, -0.04, -0.04), hi(0.04, 0.04, 0.04);
  out.push_back({"box", testing::box_cloud(lo, hi, 0.003), [=](const Vec3& p) { return testing::box_sdf(p, lo, hi); }, Vec3::Zero(), 0.08});
  out.push_back({"sphere", testing::sphere_cloud(Vec3::Zero(), 0.05, 0.003), [](const Vec3& p) { return p.norm() - 0.05; }, Vec3::Zero(), 0.09});
  // Holes of radius 4.5 mm (about 10 mm of missing data across, half the tool's diameter) on a
  // 3 cm pitch; a sphere of contact radius r_c sinks r_c - sqrt(r_c^2 - a^2) into a hole of radius a.
  auto holed = testing::plane_cloud(0.0025, 0.12);
  std::vector<Vec3> holes;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) holes.emplace_back(0.03 * i, 0.03 * j, 0.0);
  testing::punch_holes(holed, holes, 0.0045);
  out.push_back({"holed plane", holed, [](const Vec3& p) { return p.z(); }, Vec3(0, 0, 0), 0.06});
  return out;
}

// 2,500 seeded random paths per shape (10,000 in all), 12 ticks each, steps of up to 5 mm per
// tick aimed through the shape: the tool sphere never penetrates the true surface by > 0.5 mm.
TEST(Proxy, TenThousandRandomPathsNeverPenetrateTheTrueSurface) {
  const HapticsSettings s = regional_only();
  const double r_tool = s.regional.tool_radius_m;
  int shape_id = 0;
  long deep_hips = 0;
  for (const Shape& shape : shapes()) {
    ConstraintModel model(s);
    model.update_cloud(shape.cloud);
    Rng rng = make_rng(2024, static_cast<std::uint64_t>(shape_id++));
    std::uniform_real_distribution<double> u(-1, 1), step(0.0, 0.005);
    double worst = 1e9;
    for (int path = 0; path < 2500; ++path) {
      // Start outside, 12-40 mm from the surface.
      Vec3 start;
      do {
        start = shape.centre + shape.reach * Vec3(u(rng), u(rng), u(rng));
      } while (shape.sdf(start) < r_tool + 0.002 || shape.sdf(start) > 0.04);
      const Vec3 through = shape.centre + 0.03 * Vec3(u(rng), u(rng), u(rng)) - Vec3(0, 0, 0.01);
      ConstraintState st;
      TickOutput out;
      Vec3 hip = start;
      for (int k = 0; k < 12; ++k) {
        tick(model, st, hip, out);
        const double clearance = shape.sdf(out.proxy_m) - r_tool;
        worst = std::min(worst, clearance);
        ASSERT_GT(clearance, -0.0005) << shape.name << " path " << path << " tick " << k << " proxy " << out.proxy_m.transpose()
                                      << " hip " << hip.transpose();
        ASSERT_TRUE(out.f_device_N.allFinite());
        const Vec3 dir = (through - hip).normalized() + 0.3 * Vec3(u(rng), u(rng), u(rng));
        hip += step(rng) * dir.normalized();
        deep_hips += shape.sdf(hip) < 0;
      }
    }
    RecordProperty(std::string("worst_clearance_mm_") + shape.name, std::to_string(1e3 * worst));
  }
  EXPECT_GT(deep_hips, 5000);  // the paths really do push the HIP through the surfaces
}

TEST(Proxy, FollowsTheHipInFreeSpace) {
  ConstraintModel model(regional_only());
  model.update_cloud(testing::plane_cloud(0.003, 0.1));
  ConstraintState st;
  TickOutput out;
  for (int k = 0; k < 50; ++k) {
    const Vec3 hip(0.001 * k, 0.0, 0.05);
    tick(model, st, hip, out);
    EXPECT_EQ(out.proxy_m, hip);
    EXPECT_FALSE(out.in_contact);
    EXPECT_EQ(out.f_regional_N, Vec3::Zero());
  }
}

TEST(Proxy, PressingOnAPlaneHoldsTheProxyAtTheOffsetAndPushesBack) {
  const HapticsSettings s = regional_only();
  ConstraintModel model(s);
  model.update_cloud(testing::plane_cloud(0.0025, 0.1));
  ConstraintState st;
  TickOutput out;
  const double rc = s.regional.tool_radius_m + s.regional.clearance_m;
  for (int k = 0; k <= 40; ++k) tick(model, st, Vec3(0.0, 0.0, 0.03 - 0.001 * k), out);  // down to z = -10 mm
  for (int k = 0; k < 400; ++k) tick(model, st, Vec3(0.0001 * k, 0.0, -0.01), out);      // and slide along x
  EXPECT_NEAR(out.proxy_m.z(), rc + s.regional.slide_lift_m, 1e-4);
  EXPECT_NEAR(out.proxy_m.x(), 0.0398, 1e-3);  // slid with the HIP
  EXPECT_TRUE(out.in_contact);
  // eq. (17): K (proxy - HIP) from the unlifted plane (the slide lift pulls no force), the HIP
  // 21 mm below the proxy
  EXPECT_NEAR(out.f_regional_N.z(), s.regional.stiffness_N_per_m * (out.proxy_m.z() - s.regional.slide_lift_m + 0.01), 0.05);
  // Without guidance the device is commanded the regional force as it is (the device model
  // limits it, op::renderable_force).
  EXPECT_EQ(out.f_device_N, out.f_regional_N);
}

TEST(Proxy, AFastHipDoesNotTunnelThroughAThinWall) {
  ConstraintModel model(regional_only());
  auto wall = testing::plane_cloud(0.003, 0.1);  // the plane z = 0, one point layer thick
  model.update_cloud(wall);
  ConstraintState st;
  TickOutput out;
  // 20 mm per tick straight through and far beyond.
  for (int k = 0; k < 10; ++k) {
    tick(model, st, Vec3(0.0, 0.0, 0.05 - 0.02 * k), out);
    EXPECT_GT(out.proxy_m.z(), 0.0105) << k;
  }
}

TEST(Proxy, ASurfaceMovingTowardsARestingProxyPushesItOutNeverThrough) {
  const HapticsSettings s = regional_only();
  ConstraintModel model(s);
  const double r_tool = s.regional.tool_radius_m;
  for (const double hip_z : {0.02, 0.05}) {  // HIP resting in front of the surface; the surface passes it
    ConstraintState st;
    TickOutput out;
    double z_surface = 0.0;
    for (int frame = 0; frame < 30; ++frame) {
      z_surface = 0.002 * frame;  // 2 mm per 33 ms frame, towards the proxy
      model.update_cloud(testing::plane_cloud(0.003, 0.08, z_surface));
      for (int k = 0; k < 33; ++k) {
        tick(model, st, Vec3(0.0, 0.0, hip_z), out);
        ASSERT_GT(out.proxy_m.z() - z_surface, r_tool - 0.0005) << "frame " << frame;
      }
    }
    EXPECT_GT(out.proxy_m.z(), z_surface);  // pushed out in front, never through
    EXPECT_GT(st.depenetrations, 0u);
  }
}

TEST(Proxy, TargetPointsAreNotForbiddenWhenConfigured) {
  auto c = testing::plane_cloud(0.003, 0.05, 0.0, 7);
  HapticsSettings s = regional_only();
  s.regional.target_forbidden = false;
  ConstraintModel model(s);
  model.set_target_labels({7});
  model.update_cloud(c);
  ConstraintState st;
  TickOutput out;
  tick(model, st, Vec3(0, 0, 0.02), out);
  tick(model, st, Vec3(0, 0, 0.0), out);
  EXPECT_EQ(out.proxy_m, Vec3(0, 0, 0.0));  // paper 001: the target is touched, not forbidden
  s.regional.target_forbidden = true;
  ConstraintModel forbidding(s);
  forbidding.set_target_labels({7});
  forbidding.update_cloud(c);
  ConstraintState st2;
  tick(forbidding, st2, Vec3(0, 0, 0.02), out);
  tick(forbidding, st2, Vec3(0, 0, 0.0), out);
  EXPECT_GT(out.proxy_m.z(), 0.0105);
}

}  // namespace
}  // namespace pcavr::haptics
