#pragma once
// Injected faults (issue 16): a scenario's `faults:` list, each entry a fault kind active from
// start_s for duration_s with its own parameters. The list is parsed and validated once into an
// immutable schedule (FaultsModel); FaultsState holds what the faults changed and one record per
// entry (when it was active, what it did), written to metrics.json as its `faults` array. What
// each kind does, and where, is in the README's "Faults" table; the stages act on it through the
// fault_*.hpp files, so that the loop calls each once.
#include <map>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/json.hpp"
#include "core/math.hpp"
#include "core/yaml.hpp"

namespace pcavr::teleop {

enum class FaultKind {
  kCameraDrop,         // live frames not delivered (the constraints keep the last cloud)
  kCameraFreeze,       // the last delivered frame delivered again in place of the new one
  kCameraLate,         // frames delivered delay_frames camera periods late
  kCameraInvalid,      // every depth pixel invalid; the frame is rejected
  kDepthNan,           // a fraction of the depth pixels NaN
  kDepthOutOfRange,    // a fraction of the depth pixels at value_m (outside the sensor's range)
  kMarkerLost,         // the marker not detected: the last good registration held, the frame flagged
  kDevicePacketLoss,   // no encoder reading and no force command reach across the device link
  kJointTorqueLimit,   // one joint's actuator limited to scale x its effort limit
  kArmStall,           // a brake of brake_torque_Nm on every arm joint
  kPhysicsInstability  // force_N on the tool body: MuJoCo's bad-acceleration warning
};
inline constexpr config::EnumNames<FaultKind, 11> kFaultKindNames{{{FaultKind::kCameraDrop, "camera_drop"},
                                                                   {FaultKind::kCameraFreeze, "camera_freeze"},
                                                                   {FaultKind::kCameraLate, "camera_late"},
                                                                   {FaultKind::kCameraInvalid, "camera_invalid"},
                                                                   {FaultKind::kDepthNan, "depth_nan"},
                                                                   {FaultKind::kDepthOutOfRange, "depth_out_of_range"},
                                                                   {FaultKind::kMarkerLost, "marker_lost"},
                                                                   {FaultKind::kDevicePacketLoss, "device_packet_loss"},
                                                                   {FaultKind::kJointTorqueLimit, "joint_torque_limit"},
                                                                   {FaultKind::kArmStall, "arm_stall"},
                                                                   {FaultKind::kPhysicsInstability, "physics_instability"}}};
constexpr const auto& enum_names(FaultKind) { return kFaultKindNames; }

// True for the kinds that act on live camera frames (they need cloud.source kinect, live).
bool is_camera_fault(FaultKind k);

struct FaultSpec {
  FaultKind kind = FaultKind::kCameraDrop;
  double start_s = 0;                  // active on ticks with start_s <= t < start_s + duration_s
  double duration_s = 0;
  std::map<std::string, double> params;  // kind-specific, every one present (defaults filled in)
  std::string where;                   // "file: faults[i]" for messages
};

// The schedule: immutable after parsing.
struct FaultsModel {
  std::vector<FaultSpec> faults;
  bool empty() const { return faults.empty(); }
};

// Parses the `faults:` sequence (node may be null: no faults). Unknown kinds or keys, missing
// kind, out-of-range values and camera faults without a live camera are InputErrors naming the
// file and the key (faults[i].key).
FaultsModel parse_faults(const YamlNode& node, bool live_camera);

inline bool fault_active(const FaultSpec& f, double t_s) { return t_s >= f.start_s && t_s < f.start_s + f.duration_s; }

// What one fault did in a run.
struct FaultRecord {
  double first_active_s = -1, last_active_s = -1;  // ticks it was active (-1: never)
  long ticks_active = 0;
  std::map<std::string, double> effects;  // e.g. frames_dropped, device_ticks_lost, max_gap_m
  void add(const std::string& effect, double n = 1) { effects[effect] += n; }
  void max(const std::string& effect, double v);
};

// Per-run force health, on every tick of every run (faults or not).
struct ForceHealth {
  double max_force_N = 0;        // largest |f_device|
  double max_step_N = 0;         // largest per-tick change of f_device
  long nonfinite = 0;            // ticks with a non-finite device force (must stay 0)
  Vec3 prev_N = Vec3::Zero();
  long physics_warnings = 0;     // MuJoCo warnings of any type (a fatal one stops the run first)
};

// Marks the faults active at t in their records (first/last active, ticks).
void mark_active(const FaultsModel& model, std::vector<FaultRecord>& records, double t_s);
// Adds metrics.json's `faults` array and the force health beside it (max_device_force_N,
// max_force_step_N, nonfinite_forces, physics_warnings) to `j`.
void add_faults_json(Json& j, const FaultsModel& model, const std::vector<FaultRecord>& records, const ForceHealth& health);
// Metric values for `expect:` (faults_recorded, nonfinite_forces, max_force_step_N and the
// effects summed over the faults, e.g. frames_dropped).
std::map<std::string, double> fault_metric_values(const FaultsModel& model, const std::vector<FaultRecord>& records,
                                                  const ForceHealth& health);

}  // namespace pcavr::teleop
