#include "cloud/arm_volume.hpp"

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

}  // namespace pcavr::cloud
