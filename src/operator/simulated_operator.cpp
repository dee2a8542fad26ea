#include "operator/simulated_operator.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace pcavr::op {

OperatorProfile operator_profile(const std::string& name) {
  OperatorProfile p;
  if (name == "experienced") return p;
  if (name == "novice") {
    p.name = "novice";
    p.reaction_delay_s = 0.28;
    p.fitts_a_s = 0.30;
    p.fitts_b_s_per_bit = 0.20;
    p.depth_error_sd_m = 0.045;
    p.lateral_error_sd_m = 0.012;
    p.weber_fraction = 0.22;
    p.correction_gain = 0.85;
    p.hand_stiffness_N_per_m = 220;
    p.hand_damping_Ns_per_m = 5.0;
    p.hand_mass_kg = 0.45;
    p.tremor_force_N = 0.12;
    return p;
  }
  throw InputError("unknown operator profile '" + name + "' (expected experienced or novice)");
}

namespace {

// Minimum-jerk position profile s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 and its rate.
double min_jerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
}
double min_jerk_rate(double tau) {
  if (tau <= 0 || tau >= 1) return 0;
  return 30 * tau * tau * (1 - tau) * (1 - tau);
}

}  // namespace

SimulatedOperator::SimulatedOperator(const OperatorProfile& profile, const MasterSlaveMapping& mapping,
                                     const Vec3& view_dir_base, std::uint64_t seed, double dt_s)
    : p_(profile), mapping_(mapping), view_dir_(view_dir_base.normalized()), rng_(make_rng(seed, 0x0be7a70ull)), dt_s_(dt_s) {
  if (p_.tremor_max_hz < p_.tremor_min_hz) throw InputError("operator profile: tremor_max_hz < tremor_min_hz");
  moves_.reserve(256);
  const auto n = static_cast<std::size_t>(std::lround(p_.reaction_delay_s / dt_s_)) + 1;
  ree_history_.assign(n, Vec3::Zero());
}

double SimulatedOperator::movement_time(double distance_m) const {
  return p_.fitts_a_s + p_.fitts_b_s_per_bit * std::log2(1.0 + distance_m / p_.fitts_width_m);
}

void SimulatedOperator::plan(double t_s, const Vec3& delta_world_m) {
  if (moves_.size() == moves_.capacity()) moves_.erase(moves_.begin());  // never reached in practice
  const Vec3 delta_device = mapping_.to_device(delta_world_m) / mapping_.settings().gain;
  moves_.push_back({t_s, movement_time(delta_world_m.norm()), delta_device});
  ++submovements_;
  next_decision_s_ = t_s + moves_.back().duration_s + p_.reaction_delay_s;
}

Vec3 SimulatedOperator::intended(double t_s, Vec3* velocity) const {
  Vec3 x = origin_device_m_;
  Vec3 v = Vec3::Zero();
  for (const auto& m : moves_) {
    const double tau = (t_s - m.t0_s) / m.duration_s;
    x += min_jerk(tau) * m.delta_device_m;
    v += (min_jerk_rate(tau) / m.duration_s) * m.delta_device_m;
  }
  *velocity = v;
  return x;
}

OperatorAction SimulatedOperator::act(const OperatorView& view) {
  const double t = view.t_s;
  if (!started_) {
    started_ = true;
    origin_device_m_ = view.p_device_m;
    std::normal_distribution<double> n01(0.0, 1.0);
    // Perceived target: depth error along the line of sight, lateral error across it.
    const Vec3 a = view_dir_.unitOrthogonal();
    const Vec3 b = view_dir_.cross(a);
    perceived_target_ = view.p_target_base_m + p_.depth_error_sd_m * n01(rng_) * view_dir_ +
                        p_.lateral_error_sd_m * (n01(rng_) * a + n01(rng_) * b);
    std::uniform_real_distribution<double> hz(p_.tremor_min_hz, p_.tremor_max_hz), phase(0.0, 2 * M_PI);
    tremor_hz_ = hz(rng_);
    tremor_phase_ = phase(rng_);
    tremor_dir_ = Vec3(n01(rng_), n01(rng_), n01(rng_)).normalized();
    std::fill(ree_history_.begin(), ree_history_.end(), view.p_ree_base_m);
    history_count_ = ree_history_.size();
    plan(t + p_.reaction_delay_s, perceived_target_ - view.p_ree_base_m);  // the primary reach
  }

  // What the operator sees of the end effector arrives one reaction delay late.
  ree_history_[history_head_] = view.p_ree_base_m;
  history_head_ = (history_head_ + 1) % ree_history_.size();
  const Vec3 seen_ree = ree_history_[history_head_];  // the oldest sample: delay ago

  if (!done_ && t >= next_decision_s_) {
    std::normal_distribution<double> n01(0.0, 1.0);
    const Vec3 err = view.p_target_base_m - seen_ree;
    const double e = err.norm();
    const Vec3 perceived = err + p_.weber_fraction * e * Vec3(n01(rng_), n01(rng_), n01(rng_)) / std::sqrt(3.0);
    if (perceived.norm() < p_.tolerance_m) {
      if (close_since_s_ < 0) close_since_s_ = t;
      if (t - close_since_s_ >= p_.dwell_s) done_ = true;
      next_decision_s_ = t + 0.05;
    } else {
      close_since_s_ = -1;
      no_progress_ = (e > 0.8 * last_error_m_) ? no_progress_ + 1 : 0;
      last_error_m_ = e;
      if (no_progress_ >= 2 && !lifting_ && p_.lift_m > 0) {
        lifting_ = true;
        no_progress_ = 0;
        plan(t, Vec3(0, 0, p_.lift_m));
      } else {
        lifting_ = false;
        plan(t, p_.correction_gain * perceived);
      }
    }
  }

  Vec3 v_int;
  const Vec3 x_int = intended(t, &v_int);
  OperatorAction a;
  a.hand_mass_kg = p_.hand_mass_kg;
  a.f_hand_device_N = p_.hand_stiffness_N_per_m * (x_int - view.p_device_m) +
                      p_.hand_damping_Ns_per_m * (v_int - view.v_device_m_per_s) +
                      p_.tremor_force_N * std::sin(2 * M_PI * tremor_hz_ * t + tremor_phase_) * tremor_dir_;
  effort_Ns_ += a.f_hand_device_N.norm() * dt_s_;
  a.done = done_;
  return a;
}

}  // namespace pcavr::op
