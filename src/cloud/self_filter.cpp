#include "cloud/self_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcavr::cloud {

bool inside(const Primitive& s, const Eigen::Vector3d& p_base_m) {
  const Eigen::Vector3d q = s.T_base_shape.inverse() * p_base_m;  // shape frame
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
      return std::hypot(q.x(), q.y()) <= s.size.x() + pad && std::abs(q.z()) <= s.size.y() + pad;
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
  // Bounding spheres first, and the box around all of them: most points are far from every link.
  std::vector<Eigen::Vector3f> centre(robot.size());
  std::vector<float> bound2(robot.size());
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (std::size_t k = 0; k < robot.size(); ++k) {
    const double b = robot[k].size.norm() + robot[k].size.y() + robot[k].padding_m;
    centre[k] = robot[k].T_base_shape.translation().cast<float>();
    bound2[k] = static_cast<float>(b * b) * 1.0001f + 1e-9f;  // float slack; inside() decides
    lo = lo.cwiseMin(centre[k] - Eigen::Vector3f::Constant(static_cast<float>(b) * 1.0001f));
    hi = hi.cwiseMax(centre[k] + Eigen::Vector3f::Constant(static_cast<float>(b) * 1.0001f));
  }
  std::vector<bool> keep(cloud.size(), true);
  std::size_t removed = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& pf = cloud.p_m[i];
    if ((pf.array() < lo.array()).any() || (pf.array() > hi.array()).any()) continue;
    const Eigen::Vector3d p = pf.cast<double>();
    for (std::size_t k = 0; k < robot.size(); ++k) {
      if ((pf - centre[k]).squaredNorm() > bound2[k]) continue;
      if (inside(robot[k], p)) {
        keep[i] = false;
        ++removed;
        break;
      }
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
