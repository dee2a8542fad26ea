#pragma once
// Incremental master-slave mapping, paper 000 eq. (2): the robot end effector moves from where
// it was when the mapping was indexed by the device's displacement since then, rotated into the
// base frame and scaled:  p_R = p_RI + K (R (p_P - p_PI) + T).  Orientation is mapped the same
// way. Clutching re-indexes: while the clutch is held the robot target stays put; on release the
// current device and robot poses become the new initial poses.
#include "core/config.hpp"
#include "core/math.hpp"

namespace pcavr::op {

struct MappingSettings {
  double gain = 5.0;  // K: robot metres per device metre (160 mm of stylus travel -> 0.8 m)
  // R as roll-pitch-yaw, device -> base. Default: the operator faces the table from the camera
  // side (-y), so device x (right) -> base x, device y (up) -> base z, device z (towards the
  // operator) -> base -y.
  Vec3 rpy_device_to_base_rad{M_PI / 2, 0.0, 0.0};
  Vec3 offset_base_m = Vec3::Zero();         // T, in the base frame (before scaling by K)

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("gain", gain, "K, robot metres per device metre", Range{0.01, 100.0});
    v("rpy_device_to_base_rad", rpy_device_to_base_rad, "R as roll, pitch, yaw (rad)");
    v("offset_base_m", offset_base_m, "T (m, base frame)");
  }
};

Mat3 rotation_from_rpy(const Vec3& rpy_rad);

class MasterSlaveMapping {
 public:
  explicit MasterSlaveMapping(const MappingSettings& s);

  // Sets the initial poses (p_PI, p_RI): call at start and on clutch release.
  void index(const Vec3& p_device_m, const Vec3& p_robot_base_m, const Quat& q_device = Quat::Identity(),
             const Quat& q_robot_base = Quat::Identity());

  // Paper 000 eq. (2).
  Vec3 robot_position_m(const Vec3& p_device_m) const;
  // The same incremental mapping for orientation: the device's rotation since indexing,
  // expressed in the base frame, applied to the robot's initial orientation.
  Quat robot_orientation(const Quat& q_device) const;
  // Inverse of eq. (2): the device position that maps to a robot position.
  Vec3 device_position_m(const Vec3& p_robot_base_m) const;
  // Device-frame vectors (forces) to base frame and back (rotation only).
  Vec3 to_base(const Vec3& v_device) const { return R_ * v_device; }
  Vec3 to_device(const Vec3& v_base) const { return R_.transpose() * v_base; }

  // Clutch: while engaged the robot target is frozen; on release the mapping re-indexes at the
  // current device pose so the robot does not jump.
  void set_clutch(bool engaged, const Vec3& p_device_m, const Quat& q_device = Quat::Identity());
  bool clutched() const { return clutched_; }

  const MappingSettings& settings() const { return s_; }

 private:
  MappingSettings s_;
  Mat3 R_;
  Vec3 p_PI_ = Vec3::Zero(), p_RI_ = Vec3::Zero();
  Quat q_PI_ = Quat::Identity(), q_RI_ = Quat::Identity();
  bool clutched_ = false;
  Vec3 frozen_p_ = Vec3::Zero();
  Quat frozen_q_ = Quat::Identity();
};

}  // namespace pcavr::op
