#include "teleop/fault_stage.hpp"

#include <cmath>

#include "core/error.hpp"

namespace pcavr::teleop {

namespace {

std::vector<const char*> effects_of(FaultKind k) {
  switch (k) {
    case FaultKind::kCameraDrop: return {"frames_dropped"};
    case FaultKind::kCameraFreeze: return {"frames_frozen"};
    case FaultKind::kCameraLate: return {"frames_delayed", "frames_skipped"};
    case FaultKind::kCameraInvalid: return {"frames_corrupted", "frames_rejected", "pixels_corrupted", "readings_rejected"};
    case FaultKind::kDepthNan:
    case FaultKind::kDepthOutOfRange: return {"frames_corrupted", "pixels_corrupted", "readings_rejected"};
    case FaultKind::kMarkerLost: return {"registrations_held"};
    case FaultKind::kDevicePacketLoss: return {"device_ticks_lost", "max_force_decay_s", "max_link_force_step_N", "recovery_ticks"};
    case FaultKind::kJointTorqueLimit:
    case FaultKind::kArmStall: return {"max_proxy_slave_gap_m", "max_following_error_m", "guard_restarts"};
    case FaultKind::kPhysicsInstability: return {};
  }
  return {};
}

bool lost_at(const FaultsModel& m, double t, int* index) {
  for (std::size_t i = 0; i < m.faults.size(); ++i)
    if (m.faults[i].kind == FaultKind::kDevicePacketLoss && fault_active(m.faults[i], t)) {
      *index = static_cast<int>(i);
      return true;
    }
  return false;
}

}  // namespace

FaultsState make_faults_state(const FaultsModel& m) {
  FaultsState s;
  s.records.resize(m.faults.size());
  for (std::size_t i = 0; i < m.faults.size(); ++i)
    for (const char* e : effects_of(m.faults[i].kind)) s.records[i].effects[e] = 0;
  return s;
}

void faults_begin_tick(const FaultsModel& m, FaultsState& s, sim::Rig& rig, double t) {
  if (m.empty()) return;
  mark_active(m, s.records, t);
  apply_arm_faults(m, s.arm, rig, t);
}

Vec3 faults_hip(const FaultsModel& m, FaultsState& s, double t, const Vec3& hip) {
  if (m.empty()) return hip;
  int i = -1;
  return device_link_hip(lost_at(m, t, &i), s.device, hip);
}

Vec3 faults_force(const FaultsModel& m, FaultsState& s, double t, const Vec3& f_cmd, const Vec3& f_prev, double peak_N,
                  double dt) {
  if (m.empty()) return f_cmd;
  int i = -1;
  const bool lost = lost_at(m, t, &i);
  const bool was_recovering = s.device.recovering;
  const Vec3 f = device_link_force(lost, s.device, f_cmd, f_prev, peak_N, dt);
  if (lost) {
    FaultRecord& r = s.records[static_cast<std::size_t>(i)];
    r.add("device_ticks_lost");
    r.max("max_link_force_step_N", (f - f_prev).norm());
    // Time from the loss to a zero force: the ramp's length, as rendered.
    if (f.norm() > 0) r.max("max_force_decay_s", t + dt - m.faults[static_cast<std::size_t>(i)].start_s);
  } else if (was_recovering || s.device.recovering) {
    // Credit the slew back to the last loss that ended.
    for (std::size_t k = m.faults.size(); k-- > 0;)
      if (m.faults[k].kind == FaultKind::kDevicePacketLoss && t >= m.faults[k].start_s) {
        s.records[k].add("recovery_ticks");
        s.records[k].max("max_link_force_step_N", (f - f_prev).norm());
        break;
      }
  }
  return f;
}

bool faults_sensing_step(const FaultsModel& m, FaultsState& s, const SensingModel& sensing, SensingState& ss,
                         const sim::World& world, long tick, double t, int seed) {
  if (m.empty()) return sensing_step(sensing, ss, world, tick);
  return faulted_sensing_step(sensing, ss, world, tick, t, static_cast<std::uint64_t>(seed), m, s.records, s.camera);
}

void faults_before_slave_end(const FaultsModel& m, FaultsState& s, sim::Rig& rig) {
  if (m.empty()) return;
  s.guard_restarted = guard_following_error(rig, &s.following_error_m);
}

void faults_end_tick(const FaultsModel& m, FaultsState& s, const sim::World& world, double t, const Vec3& f, double peak_N,
                     const Vec3& proxy, const Vec3& ree) {
  try {
    sim::check_physics_warnings(world.data(), s.physics, t);
  } catch (const PhysicsError& e) {
    std::string active;
    for (const auto& f : m.faults)
      if (fault_active(f, t)) active += (active.empty() ? "" : ", ") + std::string(config::name_of(f.kind));
    if (active.empty()) throw;
    throw PhysicsError(std::string(e.what()) + " (injected faults active: " + active + ")", e.t_s);
  }
  ForceHealth& h = s.health;
  h.physics_warnings = s.physics.total;
  if (!f.allFinite()) {
    ++h.nonfinite;
    throw RuntimeError("the device force is not finite at t = " + format_double(t) + " s");
  }
  const double n = f.norm();
  if (n > peak_N * (1 + 1e-9))
    throw RuntimeError("the device force " + format_double(n) + " N exceeds its peak rating " + format_double(peak_N) +
                       " N at t = " + format_double(t) + " s");
  h.max_force_N = std::max(h.max_force_N, n);
  h.max_step_N = std::max(h.max_step_N, (f - h.prev_N).norm());
  h.prev_N = f;
  for (std::size_t i = 0; i < m.faults.size(); ++i) {
    const FaultSpec& fs = m.faults[i];
    if ((fs.kind != FaultKind::kJointTorqueLimit && fs.kind != FaultKind::kArmStall) || !fault_active(fs, t)) continue;
    s.records[i].max("max_proxy_slave_gap_m", (proxy - ree).norm());
    s.records[i].max("max_following_error_m", s.following_error_m);
    if (s.guard_restarted) s.records[i].add("guard_restarts");
  }
}

}  // namespace pcavr::teleop
