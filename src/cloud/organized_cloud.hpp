#pragma once
// The papers' point cloud pre-filter (paper 000, section Point cloud pre-filter) over an
// organised cloud: depth + RGB -> organised coloured cloud in the camera frame -> pass-through
// to the workspace limits -> 5x5x5 median -> dense cloud in the robot base frame by eq. (1).
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "cloud/point_cloud.hpp"
#include "cloud/rgbd.hpp"

namespace pcavr::cloud {

// One point per pixel in the camera (optical) frame, metres; holes are NaN and invalid.
struct OrganizedCloud {
  int width = 0, height = 0;
  std::vector<Eigen::Vector3f> p_cam_m;  // NaN where there is no reading
  std::vector<std::uint32_t> rgb;        // 0x00RRGGBB per pixel (0 where there is no colour)
  std::size_t valid = 0;                 // points that are not holes
  bool is_valid(std::size_t i) const { return !std::isnan(p_cam_m[i].z()); }
};

// Back-projects depth (z along the optical axis) with the pinhole intrinsics. Zero, negative,
// NaN and infinite depths become holes: NaN never reaches a point. `rgb` may be null; otherwise
// it must match the depth image's size (InputError otherwise). When no pixel is valid the cloud
// has no valid point and *warning (if given) says so.
void depth_to_organized(const DepthImage& depth, const RgbImage* rgb, const Intrinsics& K, OrganizedCloud& out,
                        std::string* warning = nullptr);

// Axis-aligned workspace box in the robot base frame (m). Paper 000 limits X and Y mainly; the
// defaults are the papers' workspace [-0.6, 0.4] x [-0.7, 0.4] x [-0.4, 0.2] m.
struct WorkspaceBox {
  Eigen::Vector3d min_base_m{-0.6, -0.7, -0.4};
  Eigen::Vector3d max_base_m{0.4, 0.4, 0.2};
};

// Pass-through filter: points whose base-frame position T_base_cam * p lies outside the box
// become holes (the organisation is kept for the median). Returns the points removed.
std::size_t pass_through(OrganizedCloud& cloud, const Eigen::Isometry3d& T_base_cam, const WorkspaceBox& box);

// Paper 000's 5x5x5 median filter on the organised cloud: the 5x5x5 neighbourhood is 5x5 pixels
// laterally by 5 depth bins of `bin_m` along the ray (+-2 bins about the centre's depth). Each
// valid point moves along its own ray to the median depth of the valid neighbours inside that
// window (the window never reaches across a depth edge larger than 2.5 bins, so edges stay sharp);
// points with fewer than `min_support` such neighbours (including themselves) are removed as
// outliers. Reads `in`, writes `out` (same size). Returns the points removed. With threads = 2 the
// bottom half of the rows runs on a second thread (same result: every pixel is independent).
std::size_t median_filter_5x5x5(const OrganizedCloud& in, OrganizedCloud& out, double bin_m = 0.01,
                                int min_support = 5, int threads = 1);

// Dense cloud in the base frame: p_base = T_base_cam p_cam, i.e. paper 000 eq. (1)
// p_w = R1 (R2 p + T2) + T1 with T_base_cam = (R1, T1) (R2, T2) (see registration.hpp).
// `pixel_index` (optional) receives each point's pixel index in the organised cloud.
PointCloud to_base_cloud(const OrganizedCloud& cloud, const Eigen::Isometry3d& T_base_cam,
                         std::vector<std::size_t>* pixel_index = nullptr);

}  // namespace pcavr::cloud
