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

TEST(ArmVolume, NoPrimitivesContainNothing) {
  const ArmVolume volume({});
  EXPECT_TRUE(volume.empty());
  EXPECT_FALSE(volume.contains(Eigen::Vector3f::Zero()));
}

}  // namespace
}  // namespace pcavr::cloud
