#pragma once
// The cloud type shared by the sensor pipeline and the constraint engine. Plain arrays, no PCL
// (PCL types are used at the boundary only: PCD files, PCL filters and search back-ends).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace pcavr::cloud {

// Segmentation labels: 0 is "not an object" (table, background): a forbidden region for the
// regional constraint but no obstacle cluster for guidance. Other labels name clusters.
inline constexpr std::int32_t kLabelNone = 0;

struct PointCloud {
  std::vector<Eigen::Vector3f> p_m;  // points, metres, in `frame`
  std::vector<std::uint32_t> rgb;    // empty, or one per point: 0x00RRGGBB
  std::vector<std::int32_t> label;   // empty, or one per point (see kLabelNone)
  std::string frame = "base";        // "base" (robot base) or "camera"

  std::size_t size() const { return p_m.size(); }
  bool empty() const { return p_m.empty(); }
  bool has_rgb() const { return !rgb.empty(); }
  bool has_labels() const { return !label.empty(); }
};

// What segmentation found: one entry per label other than kLabelNone.
struct Cluster {
  std::int32_t label = kLabelNone;
  bool is_target = false;          // target cluster (attractive pole) or obstacle cluster
  std::string name;                // e.g. "obstacle_red", "target_T1" when known
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();  // paper 000 eq. (14) P_pole for targets
  std::size_t points = 0;
};

}  // namespace pcavr::cloud
