// Hue segmentation (paper 000, Geometric property definition) and the target centroid (eq. 14).
#include <gtest/gtest.h>

#include "cloud/hue_segmentation.hpp"

namespace pcavr::cloud {
namespace {

TEST(HueSegmentation, HueOfPrimaryAndMixedColours) {
  double h, s, v;
  rgb_to_hsv(0xFF0000, h, s, v);
  EXPECT_NEAR(h, 0, 1e-9);
  EXPECT_NEAR(s, 1, 1e-9);
  rgb_to_hsv(0x00FF00, h, s, v);
  EXPECT_NEAR(h, 120, 1e-9);
  rgb_to_hsv(0x0000FF, h, s, v);
  EXPECT_NEAR(h, 240, 1e-9);
  rgb_to_hsv(0xFFFF00, h, s, v);
  EXPECT_NEAR(h, 60, 1e-9);
  rgb_to_hsv(0x808080, h, s, v);
  EXPECT_NEAR(s, 0, 1e-9);
  // Shading keeps the hue: a darker red is still red.
  rgb_to_hsv(0x400000, h, s, v);
  EXPECT_NEAR(h, 0, 1e-9);
}

// A 30 x 20 organised cloud on a plane at z = 1 m with coloured patches.
OrganizedCloud scene() {
  OrganizedCloud c;
  c.width = 30;
  c.height = 20;
  c.p_cam_m.resize(600);
  c.rgb.assign(600, 0x9A7F61);  // table brown: low saturation, no class
  for (int v = 0; v < 20; ++v)
    for (int u = 0; u < 30; ++u) {
      c.p_cam_m[v * 30 + u] = Eigen::Vector3f(0.005f * u, 0.005f * v, 1.0f);
      if (u < 8 && v < 8) c.rgb[v * 30 + u] = 0xE00C0C;                        // red patch
      if (u >= 20 && v >= 10) c.rgb[v * 30 + u] = 0xF2D90D;                    // yellow target
      if (u >= 10 && u < 16 && v >= 12) c.rgb[v * 30 + u] = 0x0D24F2;          // blue patch
    }
  c.valid = 600;
  return c;
}

TEST(HueSegmentation, ColouredPatchesBecomeClustersAndTableIsNone) {
  HueSegmentationSettings s;
  s.min_points = 10;
  const OrganizedCloud c = scene();
  const Segmentation seg = segment_by_hue(c, s);
  ASSERT_EQ(seg.clusters.size(), 3u);
  int targets = 0;
  for (const auto& cl : seg.clusters) targets += cl.is_target;
  EXPECT_EQ(targets, 1);
  EXPECT_EQ(seg.label[15 * 30 + 5], kLabelNone);       // table
  EXPECT_NE(seg.label[0], kLabelNone);                  // red
  EXPECT_EQ(seg.label[0], seg.label[7 * 30 + 7]);       // one red cluster
  EXPECT_NE(seg.label[0], seg.label[19 * 30 + 29]);     // yellow is another
  // eq. (14): the target's centroid is the mean of its points: u 20..29, v 10..19.
  for (const auto& cl : seg.clusters)
    if (cl.is_target) {
      EXPECT_EQ(cl.points, 100u);
      EXPECT_NEAR(cl.centroid_m.x(), 0.005 * 24.5, 1e-6);
      EXPECT_NEAR(cl.centroid_m.y(), 0.005 * 14.5, 1e-6);
    }
}

TEST(HueSegmentation, SameHueSeparatedInDepthGivesTwoClusters) {
  HueSegmentationSettings s;
  s.min_points = 10;
  OrganizedCloud c = scene();
  for (int v = 0; v < 8; ++v)
    for (int u = 4; u < 8; ++u) c.p_cam_m[v * 30 + u].z() = 1.2f;  // right half of red 20 cm back
  const Segmentation seg = segment_by_hue(c, s);
  EXPECT_NE(seg.label[0], seg.label[7]);
  EXPECT_EQ(seg.clusters.size(), 4u);
}

TEST(HueSegmentation, SmallClustersAreDropped) {
  HueSegmentationSettings s;
  s.min_points = 65;  // the red patch has 64 points
  const Segmentation seg = segment_by_hue(scene(), s);
  EXPECT_EQ(seg.label[0], kLabelNone);
}

TEST(HueSegmentation, UpdateCentroidsAveragesLabelledPoints) {
  PointCloud pc;
  pc.p_m = {{0, 0, 0}, {2, 0, 0}, {5, 5, 5}};
  pc.label = {1, 1, 0};
  std::vector<Cluster> cl(1);
  cl[0].label = 1;
  update_centroids(pc, cl);
  EXPECT_EQ(cl[0].points, 2u);
  EXPECT_NEAR((cl[0].centroid_m - Eigen::Vector3d(1, 0, 0)).norm(), 0, 1e-12);
}

}  // namespace
}  // namespace pcavr::cloud
