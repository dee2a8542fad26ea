#pragma once
// Hue-based colour segmentation (paper 000, section Geometric property definition): points are
// classed by their HSL/HSV hue (invariant to shading and highlights), then each class is split
// into spatially connected clusters: obstacle clusters and the target cluster(s), whose centroid
// is the attractive pole P_pole of paper 000 eq. (14).
#include <string>
#include <vector>

#include "cloud/organized_cloud.hpp"
#include "cloud/point_cloud.hpp"

namespace pcavr::cloud {

struct HueClass {
  std::string name;        // e.g. "red"
  double hue_deg = 0;      // class centre hue (deg, 0..360)
  double tolerance_deg = 15;
  bool is_target = false;
};

struct HueSegmentationSettings {
  std::vector<HueClass> classes{{"red", 0, 15, false}, {"green", 120, 20, false}, {"blue", 235, 20, false},
                                {"yellow", 55, 10, true}};
  double min_saturation = 0.55;  // below: grey/white/brown surfaces (table, floor, arm) -> no class
  double min_value = 0.08;       // below: too dark for a reliable hue
  double connect_m = 0.015;      // neighbouring pixels closer than this (3-D) join a cluster
  int min_points = 30;           // smaller clusters are dropped (label kLabelNone)
};

// Hue (deg, [0, 360)), saturation and value ([0, 1]) of an 0x00RRGGBB colour.
void rgb_to_hsv(std::uint32_t rgb, double& hue_deg, double& sat, double& val);

struct Segmentation {
  std::vector<std::int32_t> label;  // per pixel of the organised cloud; kLabelNone = no cluster
  std::vector<Cluster> clusters;    // label k is clusters[k - 1]; centroid in the camera frame
  std::vector<int> cluster_class;   // per cluster: index into settings.classes
};

// Classifies every valid coloured pixel by hue and grows 8-connected clusters of the same class
// through neighbours closer than connect_m in 3-D (the organised grid is the neighbourhood, so no
// spatial index is needed). Cluster names are "<class>_<n>".
Segmentation segment_by_hue(const OrganizedCloud& cloud, const HueSegmentationSettings& s);

// paper 000 eq. (14): P_pole is the average of the target cluster's points. Recomputes every
// cluster's centroid and point count from a labelled base-frame cloud.
void update_centroids(const PointCloud& labelled, std::vector<Cluster>& clusters);

}  // namespace pcavr::cloud
