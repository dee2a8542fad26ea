#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cloud/spatial_index.hpp"
#include "haptics/engine.hpp"
#include "haptics/implicit_surface.hpp"
#include "haptics/procedural_cloud.hpp"

namespace pcavr::haptics {
namespace {

constexpr double kR = 0.03;  // kernel radius of the regional constraint (tool 10 mm + R_f 20 mm)

double angle_deg(const Vec3& a, const Vec3& b) { return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI; }

std::unique_ptr<cloud::SpatialIndex> index_of(const cloud::PointCloud& c) {
  auto index = cloud::make_spatial_index(cloud::IndexBackend::kPcavr, 0.02);
  index->build(c.p_m, {});
  return index;
}

TEST(Wendland, WeightIsThreeAtZeroZeroAtRAndDecreasing) {
  EXPECT_DOUBLE_EQ(wendland_weight(0.0, 0.05), 3.0);
  EXPECT_DOUBLE_EQ(wendland_weight(0.05, 0.05), 0.0);
  EXPECT_DOUBLE_EQ(wendland_weight(0.06, 0.05), 0.0);
  // Hand-worked: t = 0.5 -> 0.5^6 (35/4 + 9 + 3) = 20.75 / 64
  EXPECT_NEAR(wendland_weight(0.025, 0.05), 20.75 / 64, 1e-15);
  double prev = 3.0;
  for (int i = 1; i <= 100; ++i) {
    const double w = wendland_weight(0.05 * i / 100, 0.05);
    EXPECT_LT(w, prev);
    prev = w;
  }
  EXPECT_EQ(wendland_weight(0.01, 0.0), 0.0);
  EXPECT_EQ(wendland_weight(std::nan(""), 0.05), 0.0);
}

// Queries 8-15 mm off the surface (the proxy rests 11 mm from the points; closer in, residual
// noise tilts eq. (6) more, see docs/constraints.md, "Parameters"): en within 2 deg of the true
// normal, f within 0.5 mm of the signed distance.
template <class Truth>
void check_surface(const cloud::PointCloud& c, Truth truth, const std::vector<Vec3>& queries) {
  auto index = index_of(c);
  for (const Vec3& q : queries) {
    Vec3 n_true;
    const double d_true = truth(q, &n_true);
    const LocalSurface s = surface_at(*index, ~0u, q, kR);
    ASSERT_TRUE(s.valid) << q.transpose();
    EXPECT_LT(angle_deg(s.en, n_true), 2.0) << q.transpose();
    EXPECT_NEAR(implicit_value(s, q), d_true, 0.0005) << q.transpose();
    EXPECT_TRUE(within_local_bounds(s, q, 1e-9));
  }
}

std::vector<Vec3> plane_queries(std::uint64_t seed) {
  Rng rng = make_rng(seed);
  std::uniform_real_distribution<double> u(-0.1, 0.1), h(0.008, 0.015);
  std::vector<Vec3> q;
  for (int i = 0; i < 200; ++i) q.emplace_back(u(rng), u(rng), h(rng));
  return q;
}

TEST(ImplicitSurface, PlaneNormalAndDistanceMatchWithAndWithoutNoise) {
  auto truth = [](const Vec3& q, Vec3* n) { *n = Vec3::UnitZ(); return q.z(); };
  auto c = testing::plane_cloud(0.0025, 0.15);
  check_surface(c, truth, plane_queries(1));
  testing::add_noise(c, 0.0005, 2);  // residual noise after the median pre-filter
  check_surface(c, truth, plane_queries(3));
}

TEST(ImplicitSurface, BoxFacesMatchAwayFromEdges) {
  const Vec3 lo(-0.1, -0.1, 0.0), hi(0.1, 0.1, 0.12);
  auto c = testing::box_cloud(lo, hi, 0.0025);
  testing::add_noise(c, 0.0005, 4);
  auto truth = [&](const Vec3& q, Vec3* n) {
    const Vec3 centre = 0.5 * (lo + hi);
    const Vec3 rel = (q - centre).cwiseQuotient(0.5 * (hi - lo));
    int axis;
    rel.cwiseAbs().maxCoeff(&axis);
    *n = Vec3::Zero();
    (*n)[axis] = rel[axis] > 0 ? 1 : -1;
    return testing::box_sdf(q, lo, hi);
  };
  Rng rng = make_rng(5);
  std::uniform_real_distribution<double> u(-0.06, 0.06), h(0.008, 0.015);
  std::vector<Vec3> q;
  for (int i = 0; i < 60; ++i) {
    q.emplace_back(hi.x() + h(rng), u(rng), 0.06 + u(rng) * 0.5);   // +x face
    q.emplace_back(u(rng), lo.y() - h(rng), 0.06 + u(rng) * 0.5);   // -y face
    q.emplace_back(u(rng), u(rng), hi.z() + h(rng));                // top
  }
  check_surface(c, truth, q);
}

TEST(ImplicitSurface, SphereNormalAndDistanceMatch) {
  const Vec3 centre(0.0, 0.0, 0.2);
  const double radius = 0.1;
  auto c = testing::sphere_cloud(centre, radius, 0.0025);
  auto truth = [&](const Vec3& q, Vec3* n) { *n = (q - centre).normalized(); return (q - centre).norm() - radius; };
  Rng rng = make_rng(6);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> h(0.008, 0.015);
  std::vector<Vec3> q;
  for (int i = 0; i < 200; ++i) q.push_back(centre + (radius + h(rng)) * Vec3(g(rng), g(rng), g(rng)).normalized());
  check_surface(c, truth, q);
  testing::add_noise(c, 0.0005, 7);
  check_surface(c, truth, q);
}

TEST(ImplicitSurface, SumsGiveWeightedCentreAndNormalByHand) {
  // Two points symmetric about the query's foot: ep is their midpoint, en points at the query.
  SurfaceSums s;
  const Eigen::Vector3f q(0, 0, 0.01f);
  const float x[] = {-0.005f, 0.005f}, y[] = {0, 0}, z[] = {0, 0};
  accumulate_surface(s, q, 0.02, x, y, z, 2);
  const LocalSurface ls = surface_from_sums(s, q.cast<double>());
  ASSERT_TRUE(ls.valid);
  EXPECT_NEAR((ls.ep_m - Vec3::Zero()).norm(), 0, 1e-9);
  EXPECT_NEAR(angle_deg(ls.en, Vec3::UnitZ()), 0, 1e-6);
  EXPECT_NEAR(implicit_value(ls, q.cast<double>()), 0.01, 1e-9);
  EXPECT_NEAR(ls.weight, 2 * wendland_weight(std::sqrt(0.005 * 0.005 + 0.0001), 0.02), 1e-6);
  EXPECT_TRUE(within_local_bounds(ls, Vec3(0.004, 0, 0.02), 1e-9));
  EXPECT_FALSE(within_local_bounds(ls, Vec3(0.02, 0, 0.02), 1e-9));  // beyond X_lim
  EXPECT_NEAR(implicit_value(ls, project_to_isosurface(ls, Vec3(0.003, 0, 0.004), 0.011)), 0.011, 1e-12);
}

TEST(ImplicitSurface, QueryOnTheCentreIsInvalidButFinite) {
  SurfaceSums s;
  const Eigen::Vector3f q(0.1f, 0.2f, 0.3f);
  const float x[] = {0.1f}, y[] = {0.2f}, z[] = {0.3f};
  accumulate_surface(s, q, 0.02, x, y, z, 1);
  const LocalSurface ls = surface_from_sums(s, q.cast<double>());
  EXPECT_FALSE(ls.valid);
  EXPECT_TRUE(ls.en.allFinite());
  EXPECT_TRUE(ls.ep_m.allFinite());
  EXPECT_FALSE(surface_from_sums(SurfaceSums{}, Vec3::Zero()).valid);
}

}  // namespace
}  // namespace pcavr::haptics
