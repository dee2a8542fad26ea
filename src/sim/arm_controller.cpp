#include "sim/arm_controller.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace pcavr::sim {

JointLimits joint_limits(const World& world, const std::vector<double>& urdf_velocity_rad_per_s, double velocity_scale) {
  const mjModel* m = world.model();
  const ArmIndex& a = world.arm();
  if (urdf_velocity_rad_per_s.size() != static_cast<std::size_t>(kArmDof))
    throw InputError("joint velocity limits: expected 7 values, got " + std::to_string(urdf_velocity_rad_per_s.size()));
  JointLimits l;
  l.lower_rad.resize(kArmDof);
  l.upper_rad.resize(kArmDof);
  l.velocity_rad_per_s.resize(kArmDof);
  l.effort_Nm.resize(kArmDof);
  for (int i = 0; i < kArmDof; ++i) {
    l.lower_rad[i] = m->jnt_range[2 * a.joint[i]];
    l.upper_rad[i] = m->jnt_range[2 * a.joint[i] + 1];
    l.velocity_rad_per_s[i] = urdf_velocity_rad_per_s[static_cast<std::size_t>(i)] * velocity_scale;
    l.effort_Nm[i] = m->actuator_ctrlrange[2 * a.actuator[i] + 1];
  }
  return l;
}

ArmController::ArmController(const World& world, const ArmControllerSettings& settings, JointLimits limits)
    : s_(settings), limits_(std::move(limits)), m_(world.model()), arm_(world.arm()), chain_(arm_chain_view(m_, arm_)) {
  if (s_.posture_rad.size() != static_cast<std::size_t>(kArmDof))
    throw InputError("controller posture_rad: expected 7 joint angles, got " + std::to_string(s_.posture_rad.size()));
  ref_ = world.make_data();
  pool_ = world.pool();
  jacp_.resize(static_cast<std::size_t>(3 * m_->nv));
  jacr_.resize(static_cast<std::size_t>(3 * m_->nv));
  mass_.resize(static_cast<std::size_t>(m_->nv * m_->nv));
  jac_full_.resize(6, kArmDof);
  reset(world);
}

ArmController::~ArmController() {
  World::free_data(pool_, ref_);
}

void ArmController::reset(const World& world) {
  mju_copy(ref_->qpos, world.data()->qpos, m_->nq);
  q_ref_ = world.arm_q_rad();
  qd_ref_ = VecX::Zero(kArmDof);
  reference_kinematics();
  target_p_base_m_ = reference_tcp_m();
  target_v_base_m_per_s_ = Vec3::Zero();
  target_q_base_.reset();
}

void ArmController::reference_kinematics() {
  for (int i = 0; i < kArmDof; ++i) ref_->qpos[arm_.qpos_adr[i]] = q_ref_[i];
  const mjModel* km = chain_ ? &*chain_ : m_;  // the same numbers either way, fewer bodies on the chain
  mj_kinematics(km, ref_);
  mj_comPos(km, ref_);
}

Vec3 ArmController::reference_tcp_m() const {
  const mjtNum* p = ref_->site_xpos + 3 * arm_.tcp_site;
  return Vec3(p[0], p[1], p[2]);
}

namespace {

// Damped least squares: qd = J^T (J J^T + lambda^2 I)^-1 v, plus a null-space term
// (I - J^+ J) qd_null, where J^+ is the damped pseudo-inverse.
template <int Rows>
Eigen::Matrix<double, kArmDof, 1> dls(const Eigen::Matrix<double, Rows, kArmDof>& J,
                                      const Eigen::Matrix<double, Rows, 1>& v, double lambda,
                                      const Eigen::Matrix<double, kArmDof, 1>& qd_null) {
  Eigen::Matrix<double, Rows, Rows> A = J * J.transpose();
  A.diagonal().array() += lambda * lambda;
  const Eigen::LDLT<Eigen::Matrix<double, Rows, Rows>> ldlt(A);
  const Eigen::Matrix<double, kArmDof, Rows> Jpinv = J.transpose() * ldlt.solve(Eigen::Matrix<double, Rows, Rows>::Identity());
  const Eigen::Matrix<double, kArmDof, kArmDof> N = Eigen::Matrix<double, kArmDof, kArmDof>::Identity() - Jpinv * J;
  return Jpinv * v + N * qd_null;
}

}  // namespace

void ArmController::update(World& world) {
  using Vec7 = Eigen::Matrix<double, kArmDof, 1>;
  const double dt = m_->opt.timestep;
  const mjData* d = world.data();

  // (1) Reference: one DLS step towards the target from the reference's own configuration.
  mj_jacSite(m_, ref_, jacp_.data(), jacr_.data(), arm_.tcp_site);
  for (int i = 0; i < kArmDof; ++i)
    for (int r = 0; r < 3; ++r) {
      jac_full_(r, i) = jacp_[static_cast<std::size_t>(r * m_->nv + arm_.dof_adr[i])];
      jac_full_(r + 3, i) = jacr_[static_cast<std::size_t>(r * m_->nv + arm_.dof_adr[i])];
    }
  Vec3 v = target_v_base_m_per_s_ + s_.kp_task_per_s * (target_p_base_m_ - reference_tcp_m());
  if (v.norm() > s_.max_tool_speed_m_per_s) v *= s_.max_tool_speed_m_per_s / v.norm();

  Vec7 q_post, q_ref7 = q_ref_;
  for (int i = 0; i < kArmDof; ++i) q_post[i] = s_.posture_rad[static_cast<std::size_t>(i)];
  const Vec7 qd_null = s_.null_gain_per_s * (q_post - q_ref7);

  Vec7 qd;
  if (target_q_base_) {
    const mjtNum* r = ref_->site_xmat + 9 * arm_.tcp_site;
    Mat3 R_ref;
    R_ref << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
    const Eigen::AngleAxisd err(target_q_base_->toRotationMatrix() * R_ref.transpose());
    Eigen::Matrix<double, 6, 1> twist;
    twist << v, s_.kp_orientation_per_s * err.angle() * err.axis();
    const Eigen::Matrix<double, 6, kArmDof> J = jac_full_;
    qd = dls<6>(J, twist, s_.dls_damping_m, qd_null);
  } else {
    const Eigen::Matrix<double, 3, kArmDof> J = jac_full_.topRows<3>();
    qd = dls<3>(J, Eigen::Matrix<double, 3, 1>(v), s_.dls_damping_m, qd_null);
  }

  // Velocity limits: scale the whole step so its direction is kept.
  double scale = 1.0;
  for (int i = 0; i < kArmDof; ++i) {
    const double vmax = s_.velocity_margin * limits_.velocity_rad_per_s[i];
    if (std::abs(qd[i]) > vmax) scale = std::min(scale, vmax / std::abs(qd[i]));
  }
  qd *= scale;
  // Acceleration bound on the reference, again keeping the direction of the change.
  Vec7 dqd = qd - Vec7(qd_ref_);
  const double max_dqd = s_.max_joint_accel_rad_per_s2 * dt;
  if (dqd.cwiseAbs().maxCoeff() > max_dqd) dqd *= max_dqd / dqd.cwiseAbs().maxCoeff();
  const Vec7 qd_prev = qd_ref_;
  qd = qd_prev + dqd;
  // Position limits: the reference stops at the margin.
  for (int i = 0; i < kArmDof; ++i) {
    const double lo = limits_.lower_rad[i] + s_.position_margin_rad;
    const double hi = limits_.upper_rad[i] - s_.position_margin_rad;
    const double next = std::clamp(q_ref_[i] + qd[i] * dt, lo, hi);
    qd[i] = (next - q_ref_[i]) / dt;
    q_ref_[i] = next;
  }
  const Vec7 qdd_ref = (qd - qd_prev) / dt;
  qd_ref_ = qd;
  reference_kinematics();

  // (2) Computed torque on the simulated arm, with the fresh M and bias from begin_step().
  mj_fullM(m_, mass_.data(), d->qM);
  Eigen::Matrix<double, kArmDof, kArmDof> M;
  Vec7 bias, e, ed;
  for (int i = 0; i < kArmDof; ++i) {
    const int di = arm_.dof_adr[i];
    for (int j = 0; j < kArmDof; ++j) M(i, j) = mass_[static_cast<std::size_t>(di * m_->nv + arm_.dof_adr[j])];
    bias[i] = d->qfrc_bias[di] - d->qfrc_passive[di];
    e[i] = q_ref_[i] - d->qpos[arm_.qpos_adr[i]];
    ed[i] = qd_ref_[i] - d->qvel[di];
  }
  const Vec7 tau = M * (qdd_ref + s_.joint_kp_per_s2 * e + s_.joint_kd_per_s * ed) + bias;
  for (int i = 0; i < kArmDof; ++i) {
    const double lim = limits_.effort_Nm[i];
    if (std::abs(tau[i]) > lim) ++saturated_;
    world.data()->ctrl[arm_.actuator[i]] = std::clamp(tau[i], -lim, lim);
  }
}

}  // namespace pcavr::sim
