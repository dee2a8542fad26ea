#include "haptics/device.hpp"

#include <cmath>

namespace pcavr::haptics {

Vec3 smooth_step(const Vec3& x, const Vec3& target, double tau_s, double rate_N_per_s, double dt_s) {
  const double a = tau_s > 0 ? 1.0 - std::exp(-dt_s / tau_s) : 1.0;
  Vec3 step = a * (target - x);
  if (rate_N_per_s > 0) step = clamp_norm(step, rate_N_per_s * dt_s);
  return x + step;
}

Vec3 device_output(const DeviceSettings& s, DeviceState& st, const Vec3& f_regional_N, const Vec3& f_guidance_N, double dt_s) {
  const Vec3 g = f_guidance_N.allFinite() ? f_guidance_N : Vec3::Zero();
  const Vec3 r = f_regional_N.allFinite() ? f_regional_N : Vec3::Zero();
  if (!f_guidance_N.allFinite() || !f_regional_N.allFinite()) ++st.non_finite;
  if (!st.started) {
    st.started = true;
    st.guidance_N = g;
  }
  st.guidance_N = s.smoothing ? smooth_step(st.guidance_N, g, s.guidance_time_constant_s, s.guidance_rate_limit_N_per_s, dt_s) : g;
  return r + st.guidance_N;
}

}  // namespace pcavr::haptics
