#pragma once
// Arm faults on the slave side, applied to the world's own model at the start of each tick and
// undone when they end: a joint's actuator limited to `scale` x its effort limit
// (joint_torque_limit), a brake of brake_torque_Nm on every arm joint (arm_stall: MuJoCo's
// joint friction loss, which holds the joint unless the motor exceeds it) and a force on the
// tool body (physics_instability: large enough that MuJoCo's acceleration check fails).
//
// The following-error guard keeps a held or weakened arm's gap bounded: when the tool is more
// than kMaxFollowingError_m from where the controller's reference puts it, the reference
// restarts at the arm's state (as a servo drive's following-error stop), so the torque stays
// bounded and a released arm moves on at the controller's speed limits instead of snapping to a
// reference that ran ahead. The proxy-slave gap is then bounded by the route the operator
// commands (the device workspace) and reported per fault. The loop applies it in runs with a
// faults: block only: an arm pushed against an obstacle in Environment I trips it too, and runs
// without faults stay as they were.
#include <vector>

#include "sim/rig.hpp"
#include "teleop/faults.hpp"

namespace pcavr::teleop {

inline constexpr double kMaxFollowingError_m = 0.03;

struct ArmFaultState {
  bool saved = false;
  std::vector<double> ctrlrange0;    // the arm actuators' ctrlrange (lo, hi) as loaded
  std::vector<double> frictionloss0;  // the arm dofs' friction loss as loaded
  bool changed = false;              // the model differs from the loaded one
};

// Sets the model's limits, brakes and applied force for the arm faults active at t (restores
// them when none is). No-op for a schedule without arm faults.
void apply_arm_faults(const FaultsModel& model, ArmFaultState& s, sim::Rig& rig, double t_s);
// The following-error guard (after slave_begin, before the controller's update); returns true
// when it restarted the reference. `error_m`: the tool's distance from the reference before.
bool guard_following_error(sim::Rig& rig, double* error_m = nullptr);

}  // namespace pcavr::teleop
