// Self-filter: padded primitives against analytic inside tests; the id-based filter.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cloud/self_filter.hpp"

namespace pcavr::cloud {
namespace {

TEST(SelfFilter, PaddedPrimitivesContainExactlyTheirInflatedVolume) {
  Primitive cap;
  cap.type = Primitive::Type::kCapsule;
  cap.size = Eigen::Vector3d(0.05, 0.2, 0);
  cap.padding_m = 0.01;
  cap.T_base_shape = Eigen::Translation3d(1, 0, 0) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY());
  // Axis along base x from 0.8 to 1.2.
  EXPECT_TRUE(inside(cap, {1.19, 0.0, 0.059}));
  EXPECT_FALSE(inside(cap, {1.0, 0.0, 0.061}));
  EXPECT_TRUE(inside(cap, {1.259, 0, 0}));
  EXPECT_FALSE(inside(cap, {1.261, 0, 0}));

  Primitive box;
  box.type = Primitive::Type::kBox;
  box.size = Eigen::Vector3d(0.1, 0.2, 0.3);
  box.padding_m = 0.02;
  EXPECT_TRUE(inside(box, {0.119, -0.219, 0.319}));
  EXPECT_FALSE(inside(box, {0.121, 0, 0}));

  Primitive cyl;
  cyl.type = Primitive::Type::kCylinder;
  cyl.size = Eigen::Vector3d(0.05, 0.1, 0);
  EXPECT_TRUE(inside(cyl, {0.049, 0, 0.099}));
  EXPECT_FALSE(inside(cyl, {0.051, 0, 0}));
  EXPECT_FALSE(inside(cyl, {0, 0, 0.101}));
}

// The padded cylinder's radial test decides as std::hypot does, at points a few ulps to a
// millionth of the radius either side of its surface and far from it.
TEST(SelfFilter, CylinderRadialTestDecidesAsHypotDoesAtItsSurface) {
  Primitive c;
  c.type = Primitive::Type::kCylinder;
  c.size = Eigen::Vector3d(0.045, 0.1, 0);
  c.padding_m = 0.02;
  const double r = c.size.x() + c.padding_m;
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI), z(-0.1, 0.1), e(-18, -1);
  int in = 0, out = 0;
  for (int k = 0; k < 400000; ++k) {
    const double a = angle(g), rel = (k % 2 ? 1 : -1) * std::pow(10.0, e(g));
    const double rho = k % 7 == 0 ? r : r * (1 + rel);
    const Eigen::Vector3d q(rho * std::cos(a), rho * std::sin(a), z(g));
    const bool expect = std::hypot(q.x(), q.y()) <= r && std::abs(q.z()) <= c.size.y() + c.padding_m;
    ASSERT_EQ(inside_shape_frame(c, q), expect) << q.transpose() << " rel " << rel;
    (expect ? in : out) += 1;
  }
  EXPECT_GT(in, 100000);
  EXPECT_GT(out, 100000);
}

TEST(SelfFilter, ModelFilterRemovesThePointsInsideAndKeepsColoursAligned) {
  std::mt19937_64 g(1);
  std::uniform_real_distribution<float> u(-1, 1);
  PointCloud pc;
  for (int i = 0; i < 2000; ++i) {
    pc.p_m.emplace_back(u(g), u(g), u(g));
    pc.rgb.push_back(static_cast<std::uint32_t>(i));
    pc.label.push_back(i);
  }
  Primitive s;
  s.type = Primitive::Type::kSphere;
  s.size = Eigen::Vector3d(0.5, 0, 0);
  std::size_t expect = 0;
  for (const auto& p : pc.p_m) expect += p.norm() <= 0.5f;
  const PointCloud before = pc;
  const std::size_t removed = self_filter_model(pc, {s});
  EXPECT_EQ(removed, expect);
  ASSERT_EQ(pc.size(), before.size() - expect);
  for (std::size_t k = 0; k < pc.size(); ++k) {
    EXPECT_GT(pc.p_m[k].norm(), 0.5f);
    EXPECT_EQ(before.p_m[pc.label[k]], pc.p_m[k]);
    EXPECT_EQ(pc.rgb[k], static_cast<std::uint32_t>(pc.label[k]));
  }
}

TEST(SelfFilter, IdFilterRemovesExactlyTheRobotIds) {
  PointCloud pc;
  pc.p_m.assign(6, Eigen::Vector3f::Zero());
  const std::vector<std::int32_t> ids = {-1, 0, 1, 2, 1, 7};
  const std::vector<bool> robot = {false, true, false};
  std::vector<bool> keep;
  EXPECT_EQ(self_filter_ids(pc, ids, robot, &keep), 2u);
  EXPECT_EQ(keep, (std::vector<bool>{true, true, false, true, false, true}));
  EXPECT_EQ(pc.size(), 4u);
}

}  // namespace
}  // namespace pcavr::cloud
