// ArmVolume: the per-frame point test gives cloud::inside's answer on every primitive type.
#include <gtest/gtest.h>

#include <random>

#include "cloud/arm_volume.hpp"

namespace pcavr::cloud {
namespace {

std::vector<Primitive> one_of_each() {
  std::vector<Primitive> arm;
  const Primitive::Type types[] = {Primitive::Type::kSphere, Primitive::Type::kCapsule, Primitive::Type::kCylinder,
                                   Primitive::Type::kBox, Primitive::Type::kEllipsoid};
  double x = -0.6;
  for (Primitive::Type t : types) {
    Primitive p;
    p.type = t;
    p.size = Eigen::Vector3d(0.08, 0.12, 0.05);
    p.padding_m = 0.02;
    p.T_base_shape = Eigen::Translation3d(x, 0.1, 0.3) * Eigen::AngleAxisd(0.3 + x, Eigen::Vector3d(1, 2, 3).normalized());
    arm.push_back(p);
    x += 0.3;
  }
  return arm;
}

TEST(ArmVolume, ContainsExactlyThePointsInsideSomePaddedPrimitive) {
  const std::vector<Primitive> arm = one_of_each();
  const ArmVolume volume(arm);
  std::mt19937_64 g(3);
  std::uniform_real_distribution<float> ux(-0.9f, 0.9f), uy(-0.2f, 0.4f), uz(0.0f, 0.6f);
  int in = 0;
  for (int k = 0; k < 200000; ++k) {
    const Eigen::Vector3f p(ux(g), uy(g), uz(g));
    bool expect = false;
    for (const Primitive& s : arm) expect = expect || inside(s, p.cast<double>());
    ASSERT_EQ(volume.contains(p), expect) << p.transpose();
    in += expect;
  }
  EXPECT_GT(in, 1000);  // the sample reaches inside every shape's neighbourhood, not only outside
}

// Every pixel whose ray meets the volume lies in image_rows' columns: pixels of a camera looking
// at the shapes from three poses (one close enough that a sphere reaches its plane), points along
// each pixel's ray built as the seen-free view builds them.
TEST(ArmVolume, ImageRowsHoldEveryPixelWhoseRayMeetsTheVolume) {
  const ArmVolume volume(one_of_each());
  Intrinsics K;
  K.width = 160;
  K.height = 120;
  K.fx_px = K.fy_px = 145.0;
  K.cx_px = 79.5;
  K.cy_px = 59.5;
  const Eigen::Isometry3d views[] = {
      Eigen::Translation3d(0.0, -1.4, 0.6) * Eigen::AngleAxisd(-1.9, Eigen::Vector3d::UnitX()),
      Eigen::Translation3d(0.9, -0.9, 1.0) * Eigen::AngleAxisd(-2.3, Eigen::Vector3d(1, 0.4, 0.2).normalized()),
      Eigen::Translation3d(-0.6, 0.1, 0.45) * Eigen::AngleAxisd(3.1, Eigen::Vector3d::UnitX())};  // 0.15 m above the sphere
  int met = 0;
  std::size_t tested = 0, pixels = 0;
  for (const Eigen::Isometry3d& T_base_cam : views) {
    const ArmVolume::ImageRows rows = volume.image_rows(K, T_base_cam.inverse());
    for (int v = 0; v < K.height; ++v) {
      tested += static_cast<std::size_t>(std::max(0, rows.hi[static_cast<std::size_t>(v)] - rows.lo[static_cast<std::size_t>(v)] + 1));
      for (int u = 0; u < K.width; ++u) {
        ++pixels;
        const Eigen::Vector3d unit = Eigen::Vector3d((u - K.cx_px) / K.fx_px, (v - K.cy_px) / K.fy_px, 1.0).normalized();
        for (double range = 0.01; range < 3.0; range += 0.0025) {
          const Eigen::Vector3f p_base_m = (T_base_cam * (range * unit)).cast<float>();
          if (!volume.contains(p_base_m)) continue;
          ++met;
          ASSERT_GE(u, rows.lo[static_cast<std::size_t>(v)]) << "view pixel " << u << "," << v;
          ASSERT_LE(u, rows.hi[static_cast<std::size_t>(v)]) << "view pixel " << u << "," << v;
        }
      }
    }
  }
  EXPECT_GT(met, 10000);
  EXPECT_LT(tested, pixels * 9 / 10);  // and it leaves pixels out
}

TEST(ArmVolume, NoPrimitivesContainNothing) {
  const ArmVolume volume({});
  EXPECT_TRUE(volume.empty());
  EXPECT_FALSE(volume.contains(Eigen::Vector3f::Zero()));
}

}  // namespace
}  // namespace pcavr::cloud
