#pragma once
// The motor-control laws the simulated operator follows, as free functions. Each law is cited
// where it is defined; the parameters live in OperatorProfile (simulated_operator.hpp).
#include <algorithm>
#include <cmath>

#include "core/math.hpp"

namespace pcavr::op {

// Fitts' law in the Shannon form (MacKenzie 1992): MT = a + b log2(D / W + 1) (s), for a reach of
// D metres to a target of width W metres.
inline double fitts_time_s(double a_s, double b_s_per_bit, double distance_m, double width_m) {
  return a_s + b_s_per_bit * std::log2(std::max(distance_m, 0.0) / std::max(width_m, 1e-6) + 1.0);
}

// The steering law (Accot & Zhai 1997): steering through a tunnel of width W(s) takes
// T = a + b \int ds / W(s), so the local speed is v = W / b (m/s, b in s).
inline double steering_speed_m_per_s(double corridor_width_m, double b_s) {
  return std::max(corridor_width_m, 0.0) / std::max(b_s, 1e-6);
}

// The corridor a cautious hand steers through (m): the free width it sees on either side of the
// tool less its caution margin, but never less than `fraction` of that free width or of the
// target's width (widths are judged relative to each other, Weber's law; the final approach is
// aimed at the target, Fitts' law), so a tight pass is slow and never stalls.
inline double steering_corridor_m(double free_m, double margin_m, double fraction, double min_width_m) {
  return 2.0 * std::max(free_m - margin_m, fraction * std::max(free_m, min_width_m));
}

// Maximum-likelihood fusion of two independent Gaussian cues (Ernst & Banks 2002, eq. 1-2):
// the fused sd is sigma_1 sigma_2 / sqrt(sigma_1^2 + sigma_2^2); infinity means "no cue".
inline double fused_sd(double sd_a, double sd_b) {
  if (!std::isfinite(sd_a)) return sd_b;
  if (!std::isfinite(sd_b)) return sd_a;
  return sd_a * sd_b / std::sqrt(sd_a * sd_a + sd_b * sd_b);
}
// The weight of cue a in the fused estimate: w_a = sigma_b^2 / (sigma_a^2 + sigma_b^2) (Ernst & Banks 2002).
inline double cue_weight(double sd_a, double sd_b) {
  if (!std::isfinite(sd_b)) return 1.0;
  if (!std::isfinite(sd_a)) return 0.0;
  return sd_b * sd_b / (sd_a * sd_a + sd_b * sd_b);
}

// A bearing cue fused with a position estimate: the target lies on the ray from `from_m` along
// the unit vector `bearing`; the estimate `estimate_m` (sd `sd_estimate_m`) moves towards its
// projection on that ray by the reliability weight of the bearing (sd `sd_bearing_m` across the
// ray), only across the ray (a bearing says nothing about the distance along it).
// Cues that disagree by more than kCueConflictSd of their combined sd are not fused: the bearing
// is taken to say something else (robust cue integration: Knill 2007, J. Vision 7(7):5, where
// the weight of a discrepant cue falls to zero). A bearing pointing away from the estimate is such
// a cue too. Without the gate a pull felt while the hand ran ahead of the lagging tool, across the
// target's direction, put the target at the tool itself (paper000_T3_env2 on the Kinect, seed 2).
constexpr double kCueConflictSd = 3.0;
inline Vec3 fuse_bearing(const Vec3& estimate_m, double sd_estimate_m, const Vec3& from_m, const Vec3& bearing,
                         double sd_bearing_m) {
  const double along = (estimate_m - from_m).dot(bearing);
  if (!(along > 0)) return estimate_m;
  const Vec3 on_ray = from_m + along * bearing;
  if ((on_ray - estimate_m).norm() > kCueConflictSd * std::hypot(sd_estimate_m, sd_bearing_m)) return estimate_m;
  return estimate_m + cue_weight(sd_bearing_m, sd_estimate_m) * (on_ray - estimate_m);
}

// Signal-dependent motor noise (Harris & Wolpert 1998): the sd of a movement's endpoint grows in
// proportion to the motor command, so to the mean speed D / T; `k` is the noise per unit speed (s).
inline double endpoint_sd_m(double k_s, double distance_m, double duration_s) {
  return k_s * std::max(distance_m, 0.0) / std::max(duration_s, 1e-3);
}

}  // namespace pcavr::op
