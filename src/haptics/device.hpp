#pragma once
// Device output stage of the engine: the guidance force optionally smoothed (first-order
// low-pass plus a rate limit; the paper names repulsive-force jitter as a limitation, paper 000
// Fig. 15 f, h), the regional constraint force passed through undelayed, the sum made finite.
// The device's force limits are not applied here but by the device model (op::renderable_force),
// once, where the force is rendered.
#include <cstdint>

#include "core/math.hpp"
#include "haptics/settings.hpp"

namespace pcavr::haptics {

struct DeviceState {
  bool started = false;
  Vec3 guidance_N = Vec3::Zero();   // smoothed guidance force
  std::uint64_t non_finite = 0;     // ticks whose input force was not finite (output zeroed)
};

// One tick: returns the force to command, newtons, device frame = cloud frame.
Vec3 device_output(const DeviceSettings& s, DeviceState& st, const Vec3& f_regional_N, const Vec3& f_guidance_N, double dt_s);

// First-order low-pass then rate limit (|step| <= rate*dt) of x towards the target.
Vec3 smooth_step(const Vec3& x, const Vec3& target, double tau_s, double rate_N_per_s, double dt_s);

// Clamps |f| to limit_N (direction kept).
inline Vec3 clamp_norm(const Vec3& f, double limit_N) {
  const double n = f.norm();
  return n > limit_N && n > 0 ? Vec3(f * (limit_N / n)) : f;
}

}  // namespace pcavr::haptics
