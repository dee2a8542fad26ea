#include "teleop/fault_device.hpp"

namespace pcavr::teleop {

namespace {
// `from` moved towards `to` by at most `step`.
Vec3 towards(const Vec3& from, const Vec3& to, double step) {
  const Vec3 d = to - from;
  const double n = d.norm();
  return n <= step ? to : Vec3(from + (step / n) * d);
}
}  // namespace

Vec3 device_link_hip(bool lost, DeviceLinkState& s, const Vec3& hip) {
  if (!lost) s.hip_held_base_m = hip;
  return s.hip_held_base_m;
}

Vec3 device_link_force(bool lost, DeviceLinkState& s, const Vec3& f_cmd, const Vec3& f_prev, double peak_N, double dt) {
  // A hair over the nominal slope, so that rounding never makes the ramp a tick longer.
  const double step = peak_N * dt / kPacketLossRamp_s * (1 + 1e-9);
  const Vec3 prev = f_prev.allFinite() ? f_prev : Vec3::Zero();
  if (lost) {
    s.lost = true;
    return towards(prev, Vec3::Zero(), step);
  }
  if (s.lost) s.recovering = true;
  s.lost = false;
  if (!s.recovering) return f_cmd;
  // The slew aims at what the device can render of the command (at most its peak force).
  Vec3 cmd = f_cmd.allFinite() ? f_cmd : Vec3::Zero();
  if (cmd.norm() > peak_N) cmd *= peak_N / cmd.norm();
  const Vec3 f = towards(prev, cmd, step);
  if (f == cmd) s.recovering = false;
  return f;
}

}  // namespace pcavr::teleop
