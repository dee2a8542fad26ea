#pragma once
// Device packet loss (master side): while packets are lost no encoder reading reaches the loop
// (the HIP holds its last value) and no force command reaches the device, whose own servo then
// ramps the force it renders linearly to zero at peak_force / kPacketLossRamp_s: from any
// renderable force it is zero within kPacketLossRamp_s, and it changes by at most
// peak_force x dt / kPacketLossRamp_s per tick, never a step. When packets return the rendered
// force slews to the command at the same rate until it meets it, then follows it again.
#include "core/math.hpp"

namespace pcavr::teleop {

inline constexpr double kPacketLossRamp_s = 0.05;  // rendered force from peak to zero (s)

struct DeviceLinkState {
  bool lost = false;        // packets lost on the last tick
  bool recovering = false;  // packets back, the force still slewing to the command
  Vec3 hip_held_base_m = Vec3::Zero();
};

// The HIP the loop sees: the last one received while `lost`.
Vec3 device_link_hip(bool lost, DeviceLinkState& s, const Vec3& hip_base_m);
// The force the device is to render this tick (base frame, N; the device model then limits it):
// while `lost` the last rendered force `f_prev_N` ramped towards zero, after it the command
// reached at the ramp's rate; otherwise the command itself.
Vec3 device_link_force(bool lost, DeviceLinkState& s, const Vec3& f_cmd_N, const Vec3& f_prev_N, double peak_force_N,
                       double dt_s);

}  // namespace pcavr::teleop
