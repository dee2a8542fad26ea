// Organised cloud from depth, pass-through and the 5x5x5 median (paper 000, Point cloud pre-filter).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "cloud/median_kernel.hpp"
#include "cloud/organized_cloud.hpp"
#include "core/rng.hpp"
#include "core/simd.hpp"

namespace pcavr::cloud {
namespace {

const Intrinsics kK{40, 30, 50.0, 50.0, 19.5, 14.5};

DepthImage flat(float z) {
  DepthImage d;
  d.width = kK.width;
  d.height = kK.height;
  d.z_m.assign(static_cast<std::size_t>(d.width) * d.height, z);
  return d;
}

TEST(OrganizedCloud, BackProjectionInvertsThePinholeProjection) {
  DepthImage d = flat(1.5f);
  d.z_m[7 * 40 + 31] = 2.25f;
  OrganizedCloud c;
  depth_to_organized(d, nullptr, kK, c);
  EXPECT_EQ(c.valid, d.z_m.size());
  for (int v = 0; v < 30; v += 7)
    for (int u = 0; u < 40; u += 5) {
      const Eigen::Vector3f p = c.p_cam_m[v * 40 + u];
      EXPECT_NEAR(kK.fx_px * p.x() / p.z() + kK.cx_px, u, 1e-4);
      EXPECT_NEAR(kK.fy_px * p.y() / p.z() + kK.cy_px, v, 1e-4);
      EXPECT_FLOAT_EQ(p.z(), d.at(u, v));
    }
}

TEST(OrganizedCloud, AllInvalidDepthGivesEmptyCloudAndAWarning) {
  DepthImage d = flat(0.0f);
  OrganizedCloud c;
  std::string warning;
  depth_to_organized(d, nullptr, kK, c, &warning);
  EXPECT_EQ(c.valid, 0u);
  EXPECT_NE(warning.find("no valid"), std::string::npos);
  const PointCloud pc = to_base_cloud(c, Eigen::Isometry3d::Identity());
  EXPECT_TRUE(pc.empty());
  OrganizedCloud m;
  EXPECT_EQ(median_filter_5x5x5(c, m), 0u);
  EXPECT_EQ(m.valid, 0u);
}

TEST(OrganizedCloud, NaNInfNegativeAndZeroDepthNeverReachTheCloud) {
  DepthImage d = flat(1.0f);
  const float bad[] = {0.0f, -1.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()};
  for (std::size_t i = 0; i < d.z_m.size(); i += 3) d.z_m[i] = bad[(i / 3) % 4];
  OrganizedCloud c, m;
  depth_to_organized(d, nullptr, kK, c);
  median_filter_5x5x5(c, m);
  for (const OrganizedCloud* oc : {&c, &m}) {
    const PointCloud pc = to_base_cloud(*oc, Eigen::Isometry3d::Identity());
    EXPECT_GT(pc.size(), 0u);
    for (const auto& p : pc.p_m) EXPECT_TRUE(p.allFinite() && p.z() > 0);
  }
  EXPECT_EQ(c.valid, d.z_m.size() - (d.z_m.size() + 2) / 3);
}

TEST(OrganizedCloud, MismatchedRgbSizeIsAnInputError) {
  DepthImage d = flat(1.0f);
  RgbImage rgb;
  rgb.width = 10;
  rgb.height = 10;
  rgb.rgb.assign(300, 0);
  OrganizedCloud c;
  EXPECT_ANY_THROW(depth_to_organized(d, &rgb, kK, c));
}

TEST(OrganizedCloud, PassThroughKeepsExactlyThePointsInsideTheBaseFrameBox) {
  DepthImage d = flat(1.0f);
  for (int v = 0; v < 30; ++v)
    for (int u = 0; u < 40; ++u) d.z_m[v * 40 + u] = 0.5f + 0.05f * u;
  OrganizedCloud c;
  depth_to_organized(d, nullptr, kK, c);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, -1.0);  // base = camera shifted by 1 m along z
  WorkspaceBox box{{-10, -10, 0.0}, {10, 10, 0.5}};  // keeps camera z in [1.0, 1.5]
  const std::size_t before = c.valid;
  const std::size_t removed = pass_through(c, T, box);
  EXPECT_EQ(before - removed, c.valid);
  for (std::size_t i = 0; i < c.p_cam_m.size(); ++i) {
    const float z = d.z_m[i];
    EXPECT_EQ(c.is_valid(i), z >= 1.0f && z <= 1.5f) << z;
  }
}

TEST(OrganizedCloud, MedianRemovesASpikeAndKeepsAStepEdgeSharp) {
  DepthImage d = flat(1.0f);
  for (int v = 0; v < 30; ++v)
    for (int u = 20; u < 40; ++u) d.z_m[v * 40 + u] = 1.3f;  // 0.3 m step at u = 20
  d.z_m[10 * 40 + 5] = 1.004f;                                // 4 mm bump on the near side
  d.z_m[12 * 40 + 8] = 1.5f;                                  // isolated outlier
  OrganizedCloud c, m;
  depth_to_organized(d, nullptr, kK, c);
  const std::size_t removed = median_filter_5x5x5(c, m);
  EXPECT_EQ(removed, 1u);  // the outlier has no support in its 5 depth bins
  EXPECT_FALSE(m.is_valid(12 * 40 + 8));
  EXPECT_FLOAT_EQ(m.p_cam_m[10 * 40 + 5].z(), 1.0f);  // the bump is smoothed away
  for (int v = 0; v < 30; ++v) {
    EXPECT_FLOAT_EQ(m.p_cam_m[v * 40 + 19].z(), 1.0f);  // no bleeding across the edge
    EXPECT_FLOAT_EQ(m.p_cam_m[v * 40 + 20].z(), 1.3f);
  }
  // Filtered points stay on their own pixel's ray.
  const Eigen::Vector3f a = c.p_cam_m[10 * 40 + 5], b = m.p_cam_m[10 * 40 + 5];
  EXPECT_NEAR(a.normalized().dot(b.normalized()), 1.0, 1e-6);
}

TEST(OrganizedCloud, MedianOnTwoThreadsEqualsOneThread) {
  DepthImage d;
  d.width = 64;
  d.height = 80;
  for (int i = 0; i < 64 * 80; ++i) d.z_m.push_back(i % 13 == 0 ? 0.0f : 1.0f + 0.001f * ((i * 7919) % 31));
  const Intrinsics K{64, 80, 60, 60, 31.5, 39.5};
  OrganizedCloud c, a, b;
  depth_to_organized(d, nullptr, K, c);
  EXPECT_EQ(median_filter_5x5x5(c, a, 0.01, 5, 1), median_filter_5x5x5(c, b, 0.01, 5, 2));
  EXPECT_EQ(a.valid, b.valid);
  for (std::size_t i = 0; i < a.p_cam_m.size(); ++i)
    EXPECT_TRUE(a.p_cam_m[i] == b.p_cam_m[i] || (std::isnan(a.p_cam_m[i].z()) && std::isnan(b.p_cam_m[i].z())));
}

// Brute force: the window depths within 2.5 bins of the centre, sorted, their middle (mean of the
// two middle ones for an even count).
float brute_median(const DepthImage& d, int u, int v, float half, int* n) {
  std::vector<float> z;
  const float zc = d.at(u, v);
  for (int dv = -2; dv <= 2; ++dv)
    for (int du = -2; du <= 2; ++du) {
      const int uu = u + du, vv = v + dv;
      if (uu < 0 || vv < 0 || uu >= d.width || vv >= d.height) continue;
      const float zz = d.at(uu, vv);
      if (zz > 0 && std::abs(zz - zc) <= half) z.push_back(zz);
    }
  std::sort(z.begin(), z.end());
  *n = static_cast<int>(z.size());
  return z.empty() ? 0.0f : 0.5f * (z[(z.size() - 1) / 2] + z[z.size() / 2]);
}

TEST(OrganizedCloud, MedianEqualsBruteForce) {
  // Noisy depth with holes and steps; widths that are not a multiple of the vector width.
  for (const int W : {37, 64, 83}) {
    DepthImage d;
    d.width = W;
    d.height = 29;
    Rng rng = make_rng(static_cast<std::uint64_t>(W));
    std::uniform_real_distribution<float> noise(-0.02f, 0.02f);
    std::uniform_int_distribution<int> hole(0, 9);
    for (int v = 0; v < d.height; ++v)
      for (int u = 0; u < W; ++u) d.z_m.push_back(hole(rng) == 0 ? 0.0f : (u < W / 2 ? 1.0f : 1.2f) + noise(rng));
    const Intrinsics K{W, 29, 50, 50, 0.5 * (W - 1), 14.0};
    OrganizedCloud c, m;
    depth_to_organized(d, nullptr, K, c);
    median_filter_5x5x5(c, m, 0.01, 5, 1);
    int checked = 0, even = 0;
    for (int v = 0; v < d.height; ++v)
      for (int u = 0; u < W; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * W + u;
        if (!(d.z_m[i] > 0)) {
          EXPECT_FALSE(m.is_valid(i));
          continue;
        }
        int n = 0;
        const float zm = brute_median(d, u, v, 0.025f, &n);
        if (n < 5) {
          EXPECT_FALSE(m.is_valid(i)) << u << "," << v;
          continue;
        }
        ASSERT_TRUE(m.is_valid(i)) << u << "," << v;
        EXPECT_FLOAT_EQ(m.p_cam_m[i].z(), zm) << u << "," << v << " n " << n;
        ++checked;
        even += n % 2 == 0;
      }
    EXPECT_GT(checked, W * 20);
    EXPECT_GT(even, 20);  // both middles exercised
  }
}

TEST(OrganizedCloud, EveryMedianKernelBuildGivesTheSameBits) {
  std::vector<detail::MedianRowFn> builds;
  for (const auto& [level, fn] : runnable_kernels(detail::median_row_baseline(), detail::median_row_avx2(), detail::median_row_avx512()))
    builds.push_back(fn);
  // A padded image as median_filter_5x5x5() builds it: 2 NaN columns/rows around, 16 more on the right.
  const int W = 53, H = 9, P = W + 20;
  std::vector<float> z(static_cast<std::size_t>(P) * (H + 4), std::numeric_limits<float>::quiet_NaN());
  Rng rng = make_rng(5);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) z[static_cast<std::size_t>(v + 2) * P + u + 2] = u01(rng) < 0.15f ? NAN : 1.0f + 0.05f * u01(rng);
  std::vector<std::vector<float>> med(builds.size(), std::vector<float>(W));
  std::vector<std::vector<std::int32_t>> cnt(builds.size(), std::vector<std::int32_t>(W));
  for (int v = 0; v < H; ++v) {
    for (std::size_t b = 0; b < builds.size(); ++b) builds[b](z.data() + static_cast<std::size_t>(v + 2) * P + 2, P, W, 0.025f, med[b].data(), cnt[b].data());
    for (std::size_t b = 1; b < builds.size(); ++b) {
      EXPECT_EQ(cnt[b], cnt[0]) << "row " << v << " build " << b;
      for (int u = 0; u < W; ++u)
        if (cnt[0][u] > 0) {
          EXPECT_EQ(std::memcmp(&med[b][u], &med[0][u], sizeof(float)), 0) << u;
        }
    }
  }
  std::printf("median kernel builds compared: %zu\n", builds.size());
}

TEST(OrganizedCloud, BaseCloudIsEquationOneTransformOfTheCameraPoints) {
  DepthImage d = flat(2.0f);
  OrganizedCloud c;
  depth_to_organized(d, nullptr, kK, c);
  // paper 000 eq. (1): p_w = R1 (R2 p + T2) + T1.
  const Eigen::Matrix3d R2 = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d R1 = Eigen::AngleAxisd(-1.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d T2(0.1, -0.2, 0.3), T1(1.0, 2.0, -0.5);
  Eigen::Isometry3d A = Eigen::Isometry3d::Identity(), B = Eigen::Isometry3d::Identity();
  A.linear() = R2;
  A.translation() = T2;
  B.linear() = R1;
  B.translation() = T1;
  std::vector<std::size_t> pix;
  const PointCloud pc = to_base_cloud(c, B * A, &pix);
  ASSERT_EQ(pc.size(), c.valid);
  for (std::size_t k = 0; k < pc.size(); k += 97) {
    const Eigen::Vector3d p = c.p_cam_m[pix[k]].cast<double>();
    const Eigen::Vector3d expect = R1 * (R2 * p + T2) + T1;
    EXPECT_LT((pc.p_m[k].cast<double>() - expect).norm(), 1e-5);
  }
}

}  // namespace
}  // namespace pcavr::cloud
