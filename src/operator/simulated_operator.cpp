#include "operator/simulated_operator.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "operator/motor_laws.hpp"
#include "operator/route_planner.hpp"

namespace pcavr::op {

OperatorProfile operator_profile(const std::string& name, const OperatorFit& fit) {
  OperatorProfile p;
  p.fit = fit;
  if (name == "experienced") return p;
  if (name == "novice") {
    p.name = "novice";
    p.reaction_delay_s = 0.24;
    p.fitts_a_s = 0.30;
    p.fitts_b_s_per_bit = 0.20;
    p.steering_b_s = 0.09;
    p.depth_error_sd_m = 0.035;
    p.lateral_error_sd_m = 0.010;
    p.weber_fraction = 0.14;
    p.correction_gain = 0.85;
    p.motor_noise_s = 0.015;
    p.hand_stiffness_N_per_m = 220;
    p.hand_damping_Ns_per_m = 5.0;
    p.hand_mass_kg = 0.45;
    p.tremor_force_N = 0.12;
    return p;
  }
  throw InputError("unknown operator profile '" + name + "' (expected experienced or novice)");
}

namespace {

// Minimum-jerk position profile s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 (Flash & Hogan 1985) and its rate.
double min_jerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
}
double min_jerk_rate(double tau) {
  if (tau <= 0 || tau >= 1) return 0;
  return 30 * tau * tau * (1 - tau) * (1 - tau);
}

Vec3 gaussian3(Rng& rng, double sd) {
  std::normal_distribution<double> n01(0.0, 1.0);
  const double x = n01(rng), y = n01(rng), z = n01(rng);
  return sd * Vec3(x, y, z);
}

constexpr double kPlanVoxel_m = 0.01;   // the resolution of its map of the scene
constexpr double kTouchGap_m = 0.004;      // the sphere drawn this close to a target point looks touching

}  // namespace

SimulatedOperator::SimulatedOperator(const OperatorProfile& profile, const MasterSlaveMapping& mapping,
                                     const Vec3& view_dir_base, std::uint64_t seed, double dt_s, double tolerance_m)
    : p_(profile), mapping_(mapping), rng_(make_rng(seed, 0x0be7a70ull)), dt_s_(dt_s), tolerance_m_(tolerance_m) {
  if (p_.tremor_max_hz < p_.tremor_min_hz) throw InputError("operator profile: tremor_max_hz < tremor_min_hz");
  noise_.line_of_sight = view_dir_base.normalized();
  noise_.depth_sd_m = p_.depth_error_sd_m * p_.fit.depth_sd_scale;
  noise_.lateral_sd_m = p_.lateral_error_sd_m;
  moves_.reserve(256);
  const auto n = static_cast<std::size_t>(std::lround(p_.reaction_delay_s / dt_s_)) + 1;
  ree_history_.assign(n, Vec3::Zero());
}

double SimulatedOperator::sd_position() const {
  // Any force it feels comes from the scene (a surface, an obstacle's field, the target's pull):
  // it locates the hand relative to the scene beside what it sees.
  const bool cue = t_now_ - std::max(obstacle_cue_s_, attract_cue_s_) < p_.cue_memory_s;
  return cue ? fused_sd(noise_.depth_sd_m, p_.haptic_sd_m) : noise_.depth_sd_m;
}

double SimulatedOperator::sd_target() const {
  const bool cue = t_now_ - attract_cue_s_ < p_.cue_memory_s;
  return cue ? fused_sd(noise_.depth_sd_m, p_.haptic_sd_m) : noise_.depth_sd_m;
}

void SimulatedOperator::perceive(const OperatorView& v) {
  t_now_ = v.t_s;
  const Vec3& f = v.f_felt_base_N;
  const double fn = f.norm();
  if (fn <= p_.force_threshold_N) return;
  // A force pulling towards where it believes the target is gives the target's bearing; any
  // other force says a surface is near.
  const Vec3 to_target = target_est_ - v.p_ree_base_m;
  if (to_target.norm() > 1e-6 && f.dot(to_target) > 0.5 * fn * to_target.norm()) {
    attract_cue_s_ = v.t_s;
    target_est_ = fuse_bearing(target_visual_, noise_.depth_sd_m, v.p_ree_base_m, f / fn, p_.haptic_sd_m);
  } else {
    obstacle_cue_s_ = v.t_s;
  }
}

Vec3 SimulatedOperator::relative_error(const Vec3& e) {
  std::normal_distribution<double> n01(0.0, 1.0);
  const Vec3& los = noise_.line_of_sight;
  const Vec3 a = los.unitOrthogonal(), b = los.cross(a);
  const double sd = p_.weber_fraction * e.norm();
  const double d = n01(rng_), x = n01(rng_), y = n01(rng_);
  return sd * (p_.depth_weber_ratio * d * los + x * a + y * b);
}

void SimulatedOperator::start(const OperatorView& v) {
  started_ = true;
  origin_device_m_ = v.p_device_m;
  tool_radius_m_ = v.tool_radius_m;
  std::uniform_real_distribution<double> hz(p_.tremor_min_hz, p_.tremor_max_hz), phase(0.0, 2 * M_PI);
  tremor_hz_ = hz(rng_);
  tremor_phase_ = phase(rng_);
  tremor_dir_ = gaussian3(rng_, 1.0).normalized();
  std::uniform_real_distribution<double> side(-1.0, 1.0);
  route_side_ = side(rng_);
  std::fill(ree_history_.begin(), ree_history_.end(), v.p_ree_base_m);

  // What it perceives of the displayed scene; the target is the yellow cluster when one is shown.
  const Vec3& start = start_m_ = v.p_ree_base_m;
  if (v.display_cloud && !v.display_cloud->empty()) {
    const Vec3 lo = start.cwiseMin(v.p_target_base_m) - Vec3(0.25, 0.25, 0.12);
    const Vec3 hi = start.cwiseMax(v.p_target_base_m) + Vec3(0.25, 0.25, 0.20);
    Rng perception = make_rng(rng_(), 1);
    std::vector<std::int32_t> targets;
    if (v.target_label >= 0) targets.push_back(v.target_label);
    space_ = PerceivedSpace(*v.display_cloud, targets, lo, hi, kPlanVoxel_m, noise_, perception);
    PerceptionNoise exact = noise_;
    exact.depth_sd_m = exact.lateral_sd_m = 0;
    display_ = PerceivedSpace(*v.display_cloud, targets, lo, hi, kPlanVoxel_m, exact, perception);
    const auto& c = *v.display_cloud;
    if (v.target_label >= 0 && c.has_labels())
      for (std::size_t i = 0; i < c.size(); ++i)
        if (c.label[i] == v.target_label && c.p_m[i].allFinite()) target_points_.push_back(c.p_m[i].cast<double>());
  }
  // The target relative to the hand, misjudged in proportion to its distance (Weber), more in
  // depth: the primary reach then ends with an error that grows with the distance.
  target_visual_ = target_est_ = v.p_target_base_m + relative_error(v.p_target_base_m - start);

  reach_start_s_ = v.t_s + p_.reaction_delay_s;  // the reach starts after a reaction time
}

void SimulatedOperator::plan_reach() {
  // The route: around what it perceived at the start, to above the target, then down onto it,
  // planned when the reach starts, a reaction time after the first look: by then it has felt
  // whatever the device pushes it with at rest, and that sets how sure it is of its position.
  // It keeps the tool a hand's breadth of the map (a voxel) plus its caution margin off what it sees.
  const Vec3& start = start_m_;
  RoutePlan plan;
  plan.side = route_side_;
  plan.min_clearance_m = tool_radius_m_ + kPlanVoxel_m + p_.fit.caution_gain * noise_.depth_sd_m;
  // A hand that starts lower than that (but above the target) comes down from its own height.
  double approach_m = target_points_.empty() ? 0.0 : p_.approach_height_m;
  if (start.z() > target_est_.z()) approach_m = std::min(approach_m, start.z() - target_est_.z());
  const Vec3 above = target_est_ + Vec3(0, 0, approach_m);
  // It takes the route its own speed law makes quickest (the steering law's T = int ds / W(s),
  // Accot & Zhai 1997): per metre, 1 / v_reach at the mean speed of its Fitts reach plus the
  // time the corridor of advance_route allows at the caution margin it has now. It never plans
  // closer than its tool's radius and a millimetre.
  const double reach_m = (above - start).norm();
  plan.reach_speed_m_per_s = reach_m / fitts_time_s(p_.fitts_a_s, p_.fitts_b_s_per_bit, reach_m, tolerance_m_);
  plan.steering_b_s = p_.steering_b_s;
  plan.caution_margin_m = p_.fit.caution_gain * sd_position();
  plan.width_fraction = p_.fit.width_fraction;
  plan.tool_radius_m = tool_radius_m_;
  plan.width_floor_m = tolerance_m_;
  plan.floor_clearance_m = tool_radius_m_ + 0.001;
  route_ = plan_route(space_, start, above, plan);
  if ((above - target_est_).norm() > 1e-9) route_.push_back(target_est_);
  route_end_est_ = target_est_;
  measure_route();
  const double length = route_s_.back();
  route_fitts_s_ = fitts_time_s(p_.fitts_a_s, p_.fitts_b_s_per_bit, length, tolerance_m_);
  route_noise_m_ = gaussian3(rng_, endpoint_sd_m(p_.motor_noise_s, length, route_fitts_s_) / std::sqrt(3.0));
}

void SimulatedOperator::measure_route() {
  route_s_.assign(1, 0.0);
  for (std::size_t i = 1; i < route_.size(); ++i) route_s_.push_back(route_s_.back() + (route_[i] - route_[i - 1]).norm());
}

void SimulatedOperator::retarget_route() {
  // While it is still on its way, the end of its route follows its estimate of the target (the
  // planned obstacle-avoiding part stays as planned).
  const Vec3 moved = target_est_ - route_end_est_;
  if (route_done_s_ >= 0 || moved.norm() < 1e-3 || route_.size() < 2) return;
  route_end_est_ = target_est_;
  route_.back() += moved;
  if (!target_points_.empty() && route_.size() >= 3) route_[route_.size() - 2] += moved;
  measure_route();
  route_s_now_ = std::min(route_s_now_, route_s_.back());
}

Vec3 SimulatedOperator::route_point(double s) const {
  if (route_.size() < 2) return route_.empty() ? Vec3::Zero() : route_.front();
  const auto it = std::upper_bound(route_s_.begin(), route_s_.end(), s);
  const std::size_t i = std::clamp<std::size_t>(static_cast<std::size_t>(it - route_s_.begin()), 1, route_.size() - 1);
  const double seg = route_s_[i] - route_s_[i - 1];
  const double f = seg > 0 ? std::clamp((s - route_s_[i - 1]) / seg, 0.0, 1.0) : 1.0;
  return route_[i - 1] + f * (route_[i] - route_[i - 1]);
}

void SimulatedOperator::advance_route(double t) {
  if (route_done_s_ >= 0) return;
  const double length = route_s_.back();
  double dtau = dt_s_ / route_fitts_s_;
  // Steering law: where the perceived corridor narrows, slow below the Fitts profile. The corridor
  // is the clearance beyond the tool less the caution margin; in the descent onto the target the
  // margin is set by how sure it is of the target, elsewhere by how sure it is of its position.
  const Vec3 p = route_point(route_s_now_);
  const bool descending = route_.size() >= 2 && route_s_now_ >= route_s_[route_.size() - 2] && !target_points_.empty();
  const double sd = descending ? sd_target() : sd_position();
  const double free_m = space_.clearance_m(p) - tool_radius_m_;
  const double corridor = steering_corridor_m(free_m, p_.fit.caution_gain * sd, p_.fit.width_fraction, tolerance_m_);
  const double v_steer = steering_speed_m_per_s(corridor, p_.steering_b_s);
  const double v_fitts = length * min_jerk_rate(tau_) / route_fitts_s_;
  if (v_fitts > v_steer) dtau *= v_steer / v_fitts;
  tau_ = std::min(1.0, tau_ + dtau);
  const double s_before = route_s_now_;
  route_s_now_ = length * min_jerk(tau_);
  route_speed_m_per_s_ = (route_s_now_ - s_before) / dt_s_;
  if (tau_ >= 1.0) {
    route_done_s_ = t;
    next_decision_s_ = t + p_.reaction_delay_s;
  }
}

void SimulatedOperator::plan_correction(double t_s, const Vec3& delta_world_m, double width_m) {
  if (moves_.size() == moves_.capacity()) moves_.erase(moves_.begin());  // never reached in practice
  const double d = delta_world_m.norm();
  // A correction's initiation is the reaction time before it (next_decision_s_), not a Fitts
  // intercept again: each look-and-correct cycle is a reaction time plus a short aimed movement
  // (Keele 1968; Crossman & Goodeve 1963), so the intercept is 0 here.
  const double duration = fitts_time_s(0.0, p_.fitts_b_s_per_bit, d, width_m);
  const Vec3 executed = delta_world_m + gaussian3(rng_, endpoint_sd_m(p_.motor_noise_s, d, duration) / std::sqrt(3.0));
  moves_.push_back({t_s, duration, mapping_.to_device(executed) / mapping_.settings().gain});
  ++submovements_;
  next_decision_s_ = t_s + duration + p_.reaction_delay_s;
}

Vec3 SimulatedOperator::intended(double t_s, Vec3* velocity) const {
  const double length = route_s_.empty() ? 0.0 : route_s_.back();
  const Vec3 route_base =
      route_.empty() ? Vec3(Vec3::Zero()) : Vec3(route_point(route_s_now_) - route_.front() + min_jerk(tau_) * route_noise_m_);
  Vec3 x = origin_device_m_ + mapping_.to_device(route_base) / mapping_.settings().gain;
  Vec3 v = Vec3::Zero();
  if (route_done_s_ < 0 && length > 0 && route_.size() >= 2) {
    // Along the route at the rate advance_route() chose (the tangent of the current segment).
    const Vec3 ahead = route_point(std::min(length, route_s_now_ + 1e-4));
    const Vec3 dir = (ahead - route_point(route_s_now_)).normalized();
    v = mapping_.to_device(dir * route_speed_m_per_s_) / mapping_.settings().gain;
  }
  for (const auto& m : moves_) {
    const double tau = (t_s - m.t0_s) / m.duration_s;
    x += min_jerk(tau) * m.delta_device_m;
    v += (min_jerk_rate(tau) / m.duration_s) * m.delta_device_m;
  }
  *velocity = v;
  return x;
}

void SimulatedOperator::decide(const OperatorView& view, const Vec3& seen_ree) {
  const double t = view.t_s;
  // Touching something on screen ends the doubt about depth: resting on the target, or on
  // another surface (the table, an obstacle), it sees where it is and how far the target is.
  // A target point in free space is drawn as its tolerance sphere: the cursor inside it shows.
  bool on_target = target_points_.empty() && (view.p_target_base_m - seen_ree).norm() < tolerance_m_;
  for (const Vec3& q : target_points_)
    if ((q - seen_ree).squaredNorm() <= std::pow(tool_radius_m_ + kTouchGap_m, 2)) {
      on_target = true;
      break;
    }
  const bool on_surface = !display_.empty() && display_.clearance_m(seen_ree) <= tool_radius_m_ + kTouchGap_m;
  const Vec3 e = view.p_target_base_m - seen_ree;
  Vec3 perceived;
  if (on_target || on_surface) {
    // Touching, depth is in no more doubt than the rest: a relative judgement, the same in every direction.
    perceived = e + gaussian3(rng_, p_.weber_fraction * e.norm());
  } else {
    // Each look judges the cursor relative to the target afresh, with an error proportional to
    // the distance (Weber), larger in depth. Corrections that each remove most of the error then
    // take a number of steps that grows with log(D / W): Fitts' law from iterative corrections
    // (Crossman & Goodeve 1963; Keele 1968).
    const Vec3 judged = e;
    perceived = judged + relative_error(judged);
  }
  const bool believes_there = perceived.norm() < tolerance_m_;
  if (believes_there && on_target) {
    if (close_since_s_ < 0) close_since_s_ = t;
    if (t - close_since_s_ >= p_.dwell_s) done_ = true;
    next_decision_s_ = t + 0.05;
    return;
  }
  close_since_s_ = -1;
  done_ = false;  // done means done: it resumes when it sees it is not
  if (believes_there && !on_surface && !target_points_.empty()) {
    // It thinks it is at the target but does not see the tool touch it: its depth judgement was
    // off. It probes further down, onto the target on the table.
    plan_correction(t, perceived + Vec3(0, 0, -std::max(0.5 * tolerance_m_, 0.5 * sd_target())), tolerance_m_);
    return;
  }
  const double dist = perceived.norm();
  no_progress_ = (on_surface && dist > 0.8 * last_error_m_) ? no_progress_ + 1 : 0;  // stuck against something
  last_error_m_ = dist;
  if (no_progress_ >= 3 && !lifting_ && p_.lift_m > 0) {
    lifting_ = true;
    no_progress_ = 0;
    plan_correction(t, Vec3(0, 0, p_.lift_m), tolerance_m_);
  } else {
    lifting_ = false;
    const Vec3 delta = p_.correction_gain * perceived;
    if ((on_surface || on_target) && delta.z() > 0.005) {
      // Below the target's top, resting on something (the table, an obstacle, the target's own
      // side): up first, then across (as onto a step). Straight across, the slave's tool catches
      // on the edge it rests against while the virtual robot on the screen passes over it.
      const Vec3 up(0, 0, delta.z() + 0.01);
      plan_correction(t, up, tolerance_m_);
      plan_correction(next_decision_s_ - p_.reaction_delay_s, delta - up, tolerance_m_);
    } else {
      plan_correction(t, delta, tolerance_m_);
    }
  }
}

OperatorAction SimulatedOperator::act(const OperatorView& view) {
  const double t = view.t_s;
  if (!started_) start(view);
  perceive(view);

  // What the operator sees of the end effector arrives one reaction delay late.
  ree_history_[history_head_] = view.p_ree_base_m;
  history_head_ = (history_head_ + 1) % ree_history_.size();
  const Vec3 seen_ree = ree_history_[history_head_];  // the oldest sample: delay ago

  if (route_done_s_ < 0) {
    if (route_.empty() && t >= reach_start_s_) plan_reach();
    retarget_route();
    if (t >= reach_start_s_) advance_route(t);
  } else if (t >= next_decision_s_) {
    decide(view, seen_ree);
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
