#include "teleop/fault_arm.hpp"

namespace pcavr::teleop {

namespace {
bool is_arm_fault(FaultKind k) {
  return k == FaultKind::kJointTorqueLimit || k == FaultKind::kArmStall || k == FaultKind::kPhysicsInstability;
}
}  // namespace

void apply_arm_faults(const FaultsModel& m, ArmFaultState& s, sim::Rig& rig, double t) {
  bool any = false, active = false;
  for (const auto& f : m.faults) {
    any = any || is_arm_fault(f.kind);
    active = active || (is_arm_fault(f.kind) && fault_active(f, t));
  }
  if (!any || (!active && !s.changed)) return;
  sim::World& w = rig.world();
  mjModel* mm = w.mutable_model();
  mjData* d = w.data();
  const sim::ArmIndex& arm = w.arm();
  if (!s.saved) {
    for (int i = 0; i < sim::kArmDof; ++i) {
      s.ctrlrange0.push_back(mm->actuator_ctrlrange[2 * arm.actuator[i]]);
      s.ctrlrange0.push_back(mm->actuator_ctrlrange[2 * arm.actuator[i] + 1]);
      s.frictionloss0.push_back(mm->dof_frictionloss[arm.dof_adr[i]]);
    }
    s.saved = true;
  }
  std::vector<double> scale(sim::kArmDof, 1.0);
  double brake_Nm = 0, force_N = 0;
  for (const auto& f : m.faults) {
    if (!fault_active(f, t)) continue;
    if (f.kind == FaultKind::kJointTorqueLimit) scale[static_cast<std::size_t>(f.params.at("joint")) - 1] *= f.params.at("scale");
    if (f.kind == FaultKind::kArmStall) brake_Nm += f.params.at("brake_torque_Nm");
    if (f.kind == FaultKind::kPhysicsInstability) force_N += f.params.at("force_N");
  }
  for (int i = 0; i < sim::kArmDof; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    mm->actuator_ctrlrange[2 * arm.actuator[i]] = scale[k] * s.ctrlrange0[2 * k];
    mm->actuator_ctrlrange[2 * arm.actuator[i] + 1] = scale[k] * s.ctrlrange0[2 * k + 1];
    mm->dof_frictionloss[arm.dof_adr[i]] = s.frictionloss0[k] + brake_Nm;
  }
  // The tool body's applied force (world frame), sideways so gravity does not hide it.
  const int body = mm->site_bodyid[arm.tcp_site];
  for (int j = 0; j < 6; ++j) d->xfrc_applied[6 * body + j] = 0;
  d->xfrc_applied[6 * body] = force_N;
  s.changed = active;
}

bool guard_following_error(sim::Rig& rig, double* error_m) {
  sim::ArmController& ctl = rig.controller();
  const double e = (ctl.reference_tcp_m() - rig.world().tcp_position_m()).norm();
  if (error_m) *error_m = e;
  if (e <= kMaxFollowingError_m) return false;
  ctl.reset(rig.world());
  return true;
}

}  // namespace pcavr::teleop
