#pragma once
// Coordinate registration through a fiducial marker (paper 000, section Coordinate registration,
// eq. (1)): p_w = R1 (R2 p + T2) + T1 with (R2, T2) Kinect -> marker from detecting the marker in
// the RGB image and (R1, T1) marker -> robot base from the marker's measured pose.
// The paper uses ARToolKit; here an ArUco marker (OpenCV aruco) and solvePnP.
#include <array>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "cloud/rgbd.hpp"

namespace pcavr::cloud {

struct MarkerSpec {
  int dictionary = 0;         // cv::aruco::PREDEFINED_DICTIONARY_NAME; 0 = DICT_4X4_50
  int id = 0;
  double side_m = 0.100;      // black square incl. its border
};

struct MarkerDetection {
  // Marker frame (ArUco convention): origin at the marker centre, x towards the marker image's
  // right edge, y towards its top edge, z out of the face. p_cam = T_cam_marker * p_marker.
  Eigen::Isometry3d T_cam_marker = Eigen::Isometry3d::Identity();
  std::array<Eigen::Vector2d, 4> corners_px;  // top-left, top-right, bottom-right, bottom-left
  double reprojection_rms_px = 0;
};

// Detects the marker (sub-pixel corners) and solves its pose (IPPE for squares, then
// Levenberg-Marquardt refinement). No detection -> nullopt.
std::optional<MarkerDetection> detect_marker(const RgbImage& rgb, const Intrinsics& K, const MarkerSpec& spec);

// Refines a detection with the depth image (the Kinect gives depth of the marker face too): fits a
// plane to the depth points over the plate around the marker (the marker square scaled by 1.25: the plate is 1.4 times the marker), then
// takes the marker's tilt and distance from that plane and its in-plane position and yaw from the
// corners' rays intersected with the plane (2-D Procrustes fit to the square). Out-of-plane tilt
// and distance are what a small marker's corners fix worst. Returns false (detection unchanged)
// when fewer than 50 valid depth points lie on the marker.
bool refine_marker_with_depth(MarkerDetection& det, const DepthImage& depth, const Intrinsics& K, const MarkerSpec& spec);

// Paper 000 eq. (1): T_base_cam = (R1, T1) * (R2, T2), with (R2, T2) = T_marker_cam (camera ->
// marker, the inverse of the detected pose) and (R1, T1) = T_base_marker (marker -> base).
Eigen::Isometry3d register_camera(const Eigen::Isometry3d& T_cam_marker, const Eigen::Isometry3d& T_base_marker);

struct PoseError {
  double translation_mm = 0;
  double rotation_deg = 0;
};
// Error of an estimated pose against the truth: |t_est - t_true| and the angle of R_true^T R_est.
PoseError pose_error(const Eigen::Isometry3d& T_est, const Eigen::Isometry3d& T_true);

}  // namespace pcavr::cloud
