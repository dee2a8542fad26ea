#pragma once
// The faults as one stage of the loop: the state the faults keep, and the few calls step() makes
// (faults.hpp: the schedule; fault_camera, fault_device, fault_arm: what each kind does). Without
// a faults: block each call leaves its input as it is, so a run without faults is unchanged; the
// force health and MuJoCo's warnings are checked on every run.
#include <vector>

#include "sim/physics_warnings.hpp"
#include "sim/rig.hpp"
#include "teleop/fault_arm.hpp"
#include "teleop/fault_camera.hpp"
#include "teleop/fault_device.hpp"
#include "teleop/faults.hpp"

namespace pcavr::teleop {

struct FaultsState {
  std::vector<FaultRecord> records;  // one per scheduled fault
  ForceHealth health;
  DeviceLinkState device;
  CameraFaultState camera;
  ArmFaultState arm;
  sim::PhysicsWarnings physics;
  double following_error_m = 0;  // this tick's, before the guard
  bool guard_restarted = false;
};

// One record per fault, each with its kind's effects at 0 (so expect: can name them).
FaultsState make_faults_state(const FaultsModel& model);

// Start of a tick: marks the active faults, applies (or undoes) the arm faults.
void faults_begin_tick(const FaultsModel& model, FaultsState& s, sim::Rig& rig, double t_s);
// The HIP and the force command across the device link (device_packet_loss).
Vec3 faults_hip(const FaultsModel& model, FaultsState& s, double t_s, const Vec3& hip_base_m);
Vec3 faults_force(const FaultsModel& model, FaultsState& s, double t_s, const Vec3& f_cmd_N, const Vec3& f_prev_N,
                  double peak_force_N, double dt_s);
// The camera tick: sensing_step() without faults, faulted_sensing_step() with them.
bool faults_sensing_step(const FaultsModel& model, FaultsState& s, const SensingModel& sensing, SensingState& ss,
                         const sim::World& world, long tick, double t_s, int seed);
// Before slave_end (faults only): the following-error guard (fault_arm.hpp).
void faults_before_slave_end(const FaultsModel& model, FaultsState& s, sim::Rig& rig);
// End of a tick (after the physics step): MuJoCo's warnings (PhysicsError when fatal), the force
// health (RuntimeError when the device force is not finite or above the peak rating: the device
// model must have limited it), the proxy-slave gap during arm faults, the guard's restarts.
void faults_end_tick(const FaultsModel& model, FaultsState& s, const sim::World& world, double t_s, const Vec3& f_device_N,
                     double peak_force_N, const Vec3& proxy_base_m, const Vec3& ree_base_m);

}  // namespace pcavr::teleop
