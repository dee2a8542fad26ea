#include "cloud/self_filter.hpp"

#include "cloud/arm_volume.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcavr::cloud {

bool inside(const Primitive& s, const Eigen::Vector3d& p_base_m) {
  return inside_shape_frame(s, s.T_base_shape.inverse() * p_base_m);
}

namespace {

// std::hypot(x, y) <= r, without the libm call away from the boundary: x^2 + y^2 is within a few
// ulps of the exact square (hypot within one ulp of the exact root), so outside a relative band
// of 1e-12 around r^2 both decide alike; inside the band, and for values whose squares could
// overflow or underflow, hypot decides.
bool within_radius(double x, double y, double r) {
  const double s = x * x + y * y, r2 = r * r;
  if (r > 0 && s > 1e-300 && s < 1e300 && r2 > 1e-300 && r2 < 1e300) {
    if (s < r2 * (1 - 1e-12)) return true;
    if (s > r2 * (1 + 1e-12)) return false;
  }
  return std::hypot(x, y) <= r;
}

}  // namespace

bool inside_shape_frame(const Primitive& s, const Eigen::Vector3d& q) {
  const double pad = s.padding_m;
  switch (s.type) {
    case Primitive::Type::kSphere:
      return q.norm() <= s.size.x() + pad;
    case Primitive::Type::kCapsule: {
      const double z = std::clamp(q.z(), -s.size.y(), s.size.y());
      return (q - Eigen::Vector3d(0, 0, z)).norm() <= s.size.x() + pad;
    }
    case Primitive::Type::kCylinder: {
      // Padded cylinder approximated by the Minkowski sum's bounding cylinder (rounded edges not
      // modelled: slightly conservative at the rims).
      return within_radius(q.x(), q.y(), s.size.x() + pad) && std::abs(q.z()) <= s.size.y() + pad;
    }
    case Primitive::Type::kBox:
      return (q.cwiseAbs() - s.size).maxCoeff() <= pad;
    case Primitive::Type::kEllipsoid: {
      const Eigen::Vector3d r = s.size.array() + pad;
      return (q.array() / r.array()).matrix().squaredNorm() <= 1.0;
    }
  }
  return false;
}

void keep_points(PointCloud& cloud, const std::vector<bool>& keep) {
  std::size_t j = 0;
  for (std::size_t i = 0; i < cloud.p_m.size(); ++i) {
    if (!keep[i]) continue;
    cloud.p_m[j] = cloud.p_m[i];
    if (cloud.has_rgb()) cloud.rgb[j] = cloud.rgb[i];
    if (cloud.has_labels()) cloud.label[j] = cloud.label[i];
    ++j;
  }
  cloud.p_m.resize(j);
  if (cloud.has_rgb()) cloud.rgb.resize(j);
  if (cloud.has_labels()) cloud.label.resize(j);
}

std::size_t self_filter_model(PointCloud& cloud, const std::vector<Primitive>& robot, std::vector<bool>* keep_out) {
  const ArmVolume arm(robot);
  std::vector<bool> keep(cloud.size(), true);
  std::size_t removed = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (arm.contains(cloud.p_m[i])) {
      keep[i] = false;
      ++removed;
    }
  }
  keep_points(cloud, keep);
  if (keep_out) *keep_out = std::move(keep);
  return removed;
}

std::size_t self_filter_ids(PointCloud& cloud, const std::vector<std::int32_t>& point_id,
                            const std::vector<bool>& is_robot_id, std::vector<bool>* keep_out) {
  std::vector<bool> keep(cloud.size(), true);
  std::size_t removed = 0;
  for (std::size_t i = 0; i < cloud.size() && i < point_id.size(); ++i) {
    const std::int32_t id = point_id[i];
    if (id >= 0 && static_cast<std::size_t>(id) < is_robot_id.size() && is_robot_id[id]) {
      keep[i] = false;
      ++removed;
    }
  }
  keep_points(cloud, keep);
  if (keep_out) *keep_out = std::move(keep);
  return removed;
}

}  // namespace pcavr::cloud
