#pragma once
// Self-filter: the camera sees the arm, and a regional constraint built on the arm's own points
// would hold the tool against its own wrist, so the robot's points are removed from the cloud.
// Two ways: exactly from per-point segmentation ids (simulation), and the way a real system
// must, from the link geometry at the current joint state padded by a margin.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "cloud/point_cloud.hpp"

namespace pcavr::cloud {

// A convex primitive in the base frame (m). Sizes follow MuJoCo's geom_size conventions:
// sphere r; capsule r, half-length; cylinder r, half-height; box half-extents; ellipsoid radii.
// Meshes are given as their bounding box. `padding_m` inflates the shape.
struct Primitive {
  enum class Type { kSphere, kCapsule, kCylinder, kBox, kEllipsoid };
  Type type = Type::kSphere;
  Eigen::Isometry3d T_base_shape = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double padding_m = 0;
};

// True if p (base frame) lies inside the padded primitive.
bool inside(const Primitive& s, const Eigen::Vector3d& p_base_m);
// The same test for a point already in the primitive's own frame (q = T_base_shape⁻¹ p_base_m).
bool inside_shape_frame(const Primitive& s, const Eigen::Vector3d& q_shape_m);

// Removes the points inside any primitive; returns the count removed. Keeps rgb/labels aligned.
// `keep` (optional) receives, per input point, whether it was kept.
std::size_t self_filter_model(PointCloud& cloud, const std::vector<Primitive>& robot, std::vector<bool>* keep = nullptr);

// Removes the points whose id (one per point, parallel to the cloud) is flagged in is_robot_id;
// ids < 0 or beyond the table are kept. Returns the count removed.
std::size_t self_filter_ids(PointCloud& cloud, const std::vector<std::int32_t>& point_id,
                            const std::vector<bool>& is_robot_id, std::vector<bool>* keep = nullptr);

// Keeps the points with keep[i] true (rgb and label kept aligned).
void keep_points(PointCloud& cloud, const std::vector<bool>& keep);

}  // namespace pcavr::cloud
