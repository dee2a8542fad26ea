#include "sim/rig.hpp"

namespace pcavr::sim {

Rig::Rig(const std::string& scene_path, const std::string& arm_settings_path)
    : world_(World::load(scene_path)),
      arm_(load_arm_settings(arm_settings_path)),
      controller_(std::make_unique<ArmController>(world_, arm_.controller, arm_joint_limits(world_, arm_))),
      contacts_(world_) {}

void Rig::settle_tool_at(const Vec3& p_base_m, const Quat& q_base, double timeout_s, double tol_m) {
  if ((world_.tcp_position_m() - p_base_m).norm() > tol_m) {
    ContactMonitor pre(world_);  // the pre-roll's contacts are not part of the run
    controller_->set_target(p_base_m, q_base);
    run_tracking(world_, *controller_, pre, nullptr, timeout_s);
  }
  world_.data()->time = 0;
  controller_->reset(world_);
  contacts_ = ContactMonitor(world_);
}

TrackingStats run_tracking(Rig& rig, const ToolPath* path, double duration_s) {
  return run_tracking(rig.world(), rig.controller(), rig.contacts(), path, duration_s);
}

}  // namespace pcavr::sim
