#include "haptics/device.hpp"

#include "core/thermal_limit.hpp"

#include <algorithm>
#include <cmath>

namespace pcavr::haptics {

Vec3 smooth_step(const Vec3& x, const Vec3& target, double tau_s, double rate_N_per_s, double dt_s) {
  const double a = tau_s > 0 ? 1.0 - std::exp(-dt_s / tau_s) : 1.0;
  Vec3 step = a * (target - x);
  if (rate_N_per_s > 0) step = clamp_norm(step, rate_N_per_s * dt_s);
  return x + step;
}

Vec3 device_output(const DeviceSettings& s, DeviceState& st, const Vec3& f_regional_N, const Vec3& f_guidance_N, double dt_s) {
  Vec3 g = f_guidance_N.allFinite() ? f_guidance_N : Vec3::Zero();
  const Vec3 r = f_regional_N.allFinite() ? f_regional_N : Vec3::Zero();
  if (!f_guidance_N.allFinite() || !f_regional_N.allFinite()) ++st.non_finite;
  if (!st.started) {
    st.started = true;
    st.guidance_N = g;
  }
  st.guidance_N = s.smoothing ? smooth_step(st.guidance_N, g, s.guidance_time_constant_s, s.guidance_rate_limit_N_per_s, dt_s) : g;
  Vec3 f = r + st.guidance_N;
  // Peak and, on average, continuous rating (a limit that moves with the thermal state).
  const double limit = thermal_force_limit_N(s.peak_force_N, s.continuous_force_N, st.mean_force_N);
  if (f.norm() > limit) ++st.clamped;
  f = clamp_norm(f, limit);
  const double a = 1.0 - std::exp(-dt_s / std::max(1e-6, s.continuous_time_constant_s));
  st.mean_force_N += a * (f.norm() - st.mean_force_N);
  return f;
}

}  // namespace pcavr::haptics
