#include "cloud/arm_volume.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcavr::cloud {

ArmVolume::ArmVolume(const std::vector<Primitive>& robot)
    : lo_base_m_(Eigen::Vector3f::Constant(std::numeric_limits<float>::max())), hi_base_m_(-lo_base_m_) {
  shapes_.reserve(robot.size());
  for (const Primitive& s : robot) {
    const double b = s.size.norm() + s.size.y() + s.padding_m;
    Shape sh{s, s.T_base_shape.inverse(), s.T_base_shape.translation().cast<float>(),
             static_cast<float>(b * b) * 1.0001f + 1e-9f};
    lo_base_m_ = lo_base_m_.cwiseMin(sh.centre_base_m - Eigen::Vector3f::Constant(static_cast<float>(b) * 1.0001f));
    hi_base_m_ = hi_base_m_.cwiseMax(sh.centre_base_m + Eigen::Vector3f::Constant(static_cast<float>(b) * 1.0001f));
    shapes_.push_back(sh);
  }
}

bool ArmVolume::contains(const Eigen::Vector3f& pf) const {
  if ((pf.array() < lo_base_m_.array()).any() || (pf.array() > hi_base_m_.array()).any()) return false;
  const Eigen::Vector3d p = pf.cast<double>();
  for (const Shape& s : shapes_) {
    if ((pf - s.centre_base_m).squaredNorm() > s.bound2_m2) continue;
    if (inside_shape_frame(s.primitive, s.T_shape_base * p)) return true;
  }
  return false;
}

ArmVolume::ImageRows ArmVolume::image_rows(const Intrinsics& K, const Eigen::Isometry3d& T_cam_base) const {
  ImageRows rows{std::vector<int>(static_cast<std::size_t>(K.height), K.width), std::vector<int>(static_cast<std::size_t>(K.height), -1)};
  for (const Shape& s : shapes_) {
    // The sphere contains() accepts in, widened past float rounding of the point and the test.
    const double r = std::sqrt(static_cast<double>(s.bound2_m2)) * 1.0001 + 1e-5;
    const Eigen::Vector3d c = T_cam_base * s.centre_base_m.cast<double>();
    int u0 = 0, u1 = K.width - 1, v0 = 0, v1 = K.height - 1;
    if (c.z() - r > 1e-6) {
      // Over the sphere's box, x/z and y/z take their extremes at its corners.
      const double z0 = c.z() - r, z1 = c.z() + r;
      const double a0 = std::min((c.x() - r) / z0, (c.x() - r) / z1), a1 = std::max((c.x() + r) / z0, (c.x() + r) / z1);
      const double b0 = std::min((c.y() - r) / z0, (c.y() - r) / z1), b1 = std::max((c.y() + r) / z0, (c.y() + r) / z1);
      const auto column = [](double x) { return std::clamp(x, -1e6, 1e6); };
      u0 = std::max(u0, static_cast<int>(std::floor(column(K.fx_px * a0 + K.cx_px))) - 1);
      u1 = std::min(u1, static_cast<int>(std::ceil(column(K.fx_px * a1 + K.cx_px))) + 1);
      v0 = std::max(v0, static_cast<int>(std::floor(column(K.fy_px * b0 + K.cy_px))) - 1);
      v1 = std::min(v1, static_cast<int>(std::ceil(column(K.fy_px * b1 + K.cy_px))) + 1);
    }
    if (u0 > u1) continue;
    for (int v = v0; v <= v1; ++v) {
      rows.lo[static_cast<std::size_t>(v)] = std::min(rows.lo[static_cast<std::size_t>(v)], u0);
      rows.hi[static_cast<std::size_t>(v)] = std::max(rows.hi[static_cast<std::size_t>(v)], u1);
    }
  }
  return rows;
}

}  // namespace pcavr::cloud
