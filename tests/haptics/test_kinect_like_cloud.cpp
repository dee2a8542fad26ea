// The Kinect-like cloud of the haptic-tick benchmarks (kinect_like_cloud.hpp): what
// docs/performance.md says it is (objects at 0.6-1.0 m, about 1.4 mm spacing there, a far wall,
// dropouts, no NaN reaching the engine, deterministic).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "cloud/spatial_index.hpp"
#include "haptics/kinect_like_cloud.hpp"

namespace pcavr::testing {
namespace {

TEST(KinectLikeCloud, LooksLikeAKinectViewOfTheTable) {
  const KinectLikeCloud k = kinect_like_cloud(640, 480, 42);
  const auto& c = k.cloud;
  ASSERT_EQ(c.label.size(), c.size());
  EXPECT_EQ(k.pixels, 307200u);
  EXPECT_LT(c.size(), k.pixels);         // dropouts: pixels without a reading are no points
  EXPECT_GT(c.size(), 0.9 * k.pixels);
  EXPECT_GT(k.blob_dropouts, 0u);
  EXPECT_GT(k.noise.edge_dropouts, 0u);
  double obj_lo = 1e9, obj_hi = 0, far = 0;
  std::vector<std::size_t> objects;
  for (std::size_t i = 0; i < c.size(); ++i) {
    ASSERT_TRUE(c.p_m[i].allFinite());
    const double r = c.p_m[i].cast<double>().norm();
    if (c.label[i] != cloud::kLabelNone) {
      obj_lo = std::min(obj_lo, r), obj_hi = std::max(obj_hi, r);
      objects.push_back(i);
    } else {
      far = std::max(far, r);
    }
  }
  std::printf("%zu points of %zu pixels (%zu blob, %zu edge, %zu grazing dropouts); objects %.3f-%.3f m; farthest %.2f m\n",
              c.size(), k.pixels, k.blob_dropouts, k.noise.edge_dropouts, k.noise.grazing_dropouts, obj_lo, obj_hi, far);
  EXPECT_GT(obj_lo, 0.58);
  EXPECT_LT(obj_hi, 1.0);
  EXPECT_GT(far, 3.0);  // the background wall
  // Nearest-neighbour spacing on the objects: about 1.4 mm (1.1 mm at 0.6 m, 1.9 mm at 1 m).
  auto index = cloud::make_spatial_index(cloud::IndexBackend::kPcavr, 0.05);
  index->build(c.p_m, {});
  std::vector<double> nn;
  for (std::size_t j = 0; j < objects.size(); j += objects.size() / 500) {
    const Eigen::Vector3f q = c.p_m[objects[j]];
    double best = 1;
    for (const std::uint32_t i : cloud::radius_indices(*index, q, 0.01f))
      if (i != objects[j]) best = std::min(best, double((c.p_m[i] - q).norm()));
    nn.push_back(best);
  }
  std::sort(nn.begin(), nn.end());
  std::printf("object nearest-neighbour spacing: median %.2f mm\n", 1e3 * nn[nn.size() / 2]);
  EXPECT_GT(nn[nn.size() / 2], 0.0008);
  EXPECT_LT(nn[nn.size() / 2], 0.0020);
}

TEST(KinectLikeCloud, IsDeterministic) {
  const KinectLikeCloud a = kinect_like_cloud(320, 240, 7), b = kinect_like_cloud(320, 240, 7), c = kinect_like_cloud(320, 240, 8);
  ASSERT_EQ(a.cloud.size(), b.cloud.size());
  EXPECT_TRUE(std::equal(a.cloud.p_m.begin(), a.cloud.p_m.end(), b.cloud.p_m.begin()));
  EXPECT_EQ(a.cloud.label, b.cloud.label);
  EXPECT_FALSE(a.cloud.size() == c.cloud.size() && std::equal(a.cloud.p_m.begin(), a.cloud.p_m.end(), c.cloud.p_m.begin()));
}

}  // namespace
}  // namespace pcavr::testing
