#pragma once
// Makes the tool centre point track a commanded Cartesian position (and, optionally,
// orientation) — this is how the virtual robot follows the haptic proxy.
//
// Two layers. (1) A kinematic reference q_ref integrates damped-least-squares differential IK
// towards the target with a null-space posture task, within joint position limits, velocity
// limits and an acceleration bound. (2) The simulated arm follows q_ref with computed-torque
// control, tau = M(q)(Kp e + Kd ė) + bias(q, q̇), clipped to each actuator's effort limit.
#include <mujoco/mujoco.h>

#include <optional>

#include "core/config.hpp"
#include "core/math.hpp"
#include "sim/arm_chain_view.hpp"
#include "sim/world.hpp"

namespace pcavr::sim {

struct ArmControllerSettings {
  double kp_task_per_s = 12.0;            // tool position error -> tool velocity
  double kp_orientation_per_s = 6.0;      // tool orientation error -> angular velocity
  double max_tool_speed_m_per_s = 0.5;    // cap on the commanded tool speed
  double dls_damping_m = 0.03;            // damped least squares lambda
  double null_gain_per_s = 1.0;           // posture task in the null space
  double joint_kp_per_s2 = 900.0;         // computed-torque gains (natural frequency 30 rad/s)
  double joint_kd_per_s = 60.0;
  double velocity_limit_scale = 1.0;      // 1 = the LWA 4D's real limits; >1 is a faster preset
  double velocity_margin = 0.95;          // reference stays below this fraction of the limits
  double max_joint_accel_rad_per_s2 = 6.0;
  double position_margin_rad = 0.05;      // reference keeps this far inside the position limits
  std::vector<double> posture_rad{-0.8787, 0.8235, -0.3596, 1.8777, 0.5309, 0.5358, 1.5451};  // work cell home

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("kp_task_per_s", kp_task_per_s, "tool position gain (1/s)", Range{0.0, 1000.0});
    v("kp_orientation_per_s", kp_orientation_per_s, "tool orientation gain (1/s)", Range{0.0, 1000.0});
    v("max_tool_speed_m_per_s", max_tool_speed_m_per_s, "tool speed cap (m/s)", Range{0.001, 10.0});
    v("dls_damping_m", dls_damping_m, "damped least squares lambda (m)", Range{0.0, 1.0});
    v("null_gain_per_s", null_gain_per_s, "null-space posture gain (1/s)", Range{0.0, 100.0});
    v("joint_kp_per_s2", joint_kp_per_s2, "computed-torque stiffness (1/s^2)", Range{0.0, 1e6});
    v("joint_kd_per_s", joint_kd_per_s, "computed-torque damping (1/s)", Range{0.0, 1e4});
    v("velocity_limit_scale", velocity_limit_scale, "scale on the URDF velocity limits", Range{0.1, 10.0});
    v("velocity_margin", velocity_margin, "fraction of the velocity limits used", Range{0.1, 1.0});
    v("max_joint_accel_rad_per_s2", max_joint_accel_rad_per_s2, "reference acceleration bound", Range{0.01, 1000.0});
    v("position_margin_rad", position_margin_rad, "distance kept from position limits (rad)", Range{0.0, 0.5});
    v("posture_rad", posture_rad, "null-space posture, 7 joint angles (rad)");
  }
};

// Joint limits the controller enforces, from the scene (position) and the URDF (velocity, effort).
struct JointLimits {
  VecX lower_rad, upper_rad, velocity_rad_per_s, effort_Nm;
};

// Reads position limits from the MuJoCo model, effort from the actuators' ctrlrange and velocity
// from the URDF (MuJoCo ignores URDF velocity limits) scaled by `velocity_scale`.
JointLimits joint_limits(const World& world, const std::vector<double>& urdf_velocity_rad_per_s,
                         double velocity_scale);

class ArmController {
 public:
  ArmController(const World& world, const ArmControllerSettings& settings, JointLimits limits);
  ArmController(const ArmController&) = delete;
  ArmController& operator=(const ArmController&) = delete;
  ~ArmController();

  // Restarts the reference at the arm's current joint state.
  void reset(const World& world);

  void set_target(const Vec3& p_base_m) { target_p_base_m_ = p_base_m; }
  void set_target(const Vec3& p_base_m, const Quat& q_base) {
    target_p_base_m_ = p_base_m;
    target_q_base_ = q_base;
  }
  void clear_orientation_target() { target_q_base_.reset(); }
  // Velocity feed-forward (base frame, m/s): the target's own velocity, so that a moving target
  // (the haptic proxy) is followed without the lag of the position gain alone. Zero by default.
  void set_target_velocity(const Vec3& v_base_m_per_s) { target_v_base_m_per_s_ = v_base_m_per_s; }

  // Advances the reference by one timestep and writes the arm's actuator controls. Call between
  // World::begin_step() and World::end_step().
  void update(World& world);

  const VecX& reference_q_rad() const { return q_ref_; }
  const VecX& reference_qd_rad_per_s() const { return qd_ref_; }
  Vec3 reference_tcp_m() const;  // where the reference puts the tool (base frame)
  const Vec3& target_m() const { return target_p_base_m_; }
  const JointLimits& limits() const { return limits_; }
  // Times an actuator torque was clipped to its effort limit.
  long saturated_count() const { return saturated_; }

 private:
  void reference_kinematics();

  ArmControllerSettings s_;
  JointLimits limits_;
  const mjModel* m_;
  ArmIndex arm_;
  std::optional<mjModel> chain_;  // the reference's kinematics on the arm's chain only (arm_chain_view.hpp)
  mjData* ref_ = nullptr;  // scratch data for the reference's kinematics and Jacobian
  std::shared_ptr<DataPool> pool_;  // where ref_ came from (World::make_data)
  VecX q_ref_, qd_ref_;
  Vec3 target_p_base_m_ = Vec3::Zero();
  Vec3 target_v_base_m_per_s_ = Vec3::Zero();
  std::optional<Quat> target_q_base_;
  long saturated_ = 0;
  // Scratch, sized once: no allocation in update().
  Eigen::Matrix<double, 6, Eigen::Dynamic> jac_full_;
  std::vector<mjtNum> jacp_, jacr_, mass_;
};

}  // namespace pcavr::sim
