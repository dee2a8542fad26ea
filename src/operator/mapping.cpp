#include "operator/mapping.hpp"

namespace pcavr::op {

Mat3 rotation_from_rpy(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

MasterSlaveMapping::MasterSlaveMapping(const MappingSettings& s) : s_(s), R_(rotation_from_rpy(s.rpy_device_to_base_rad)) {}

void MasterSlaveMapping::index(const Vec3& p_device_m, const Vec3& p_robot_base_m, const Quat& q_device,
                               const Quat& q_robot_base) {
  p_PI_ = p_device_m;
  p_RI_ = p_robot_base_m;
  q_PI_ = q_device;
  q_RI_ = q_robot_base;
}

Vec3 MasterSlaveMapping::robot_position_m(const Vec3& p_device_m) const {
  if (clutched_) return frozen_p_;
  return p_RI_ + s_.gain * (R_ * (p_device_m - p_PI_) + s_.offset_base_m);  // paper 000 eq. (2)
}

Quat MasterSlaveMapping::robot_orientation(const Quat& q_device) const {
  if (clutched_) return frozen_q_;
  const Quat rel_device = q_device * q_PI_.conjugate();  // device rotation since indexing (device frame)
  const Quat rel_base(R_ * rel_device.toRotationMatrix() * R_.transpose());
  return (rel_base * q_RI_).normalized();
}

Vec3 MasterSlaveMapping::device_position_m(const Vec3& p_robot_base_m) const {
  return p_PI_ + R_.transpose() * ((p_robot_base_m - p_RI_) / s_.gain - s_.offset_base_m);
}

void MasterSlaveMapping::set_clutch(bool engaged, const Vec3& p_device_m, const Quat& q_device) {
  if (engaged == clutched_) return;
  if (engaged) {
    frozen_p_ = robot_position_m(p_device_m);
    frozen_q_ = robot_orientation(q_device);
    clutched_ = true;
  } else {
    clutched_ = false;
    index(p_device_m, frozen_p_, q_device, frozen_q_);
  }
}

}  // namespace pcavr::op
