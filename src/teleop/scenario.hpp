#pragma once
// A scenario file (config/scenarios/*.yaml): scene, arm, device, operator and profile, task,
// environment (I: visual only, II: regional + guidance constraints), constraint method and
// parameters, cloud source, duration, seed and the expectations `pcavr check` holds it to.
// Unknown keys, wrong types and out-of-range values are InputErrors naming file, line and key;
// `--set key.path=value` overrides any key before it is read.
#include <string>
#include <vector>

#include "contact/scenario.hpp"
#include "core/config.hpp"
#include "estimation/affrls.hpp"
#include "haptics/settings.hpp"
#include "operator/mapping.hpp"
#include "operator/scripted_operator.hpp"
#include "operator/simulated_operator.hpp"
#include "teleop/link_settings.hpp"
#include "teleop/faults.hpp"
#include "teleop/scene_cloud.hpp"

namespace pcavr::teleop {

// The scenario's choices, read by name from the YAML (config::EnumNames) and compared as values.
enum class OperatorKind { kScripted, kReplay, kSimulated };
inline constexpr config::EnumNames<OperatorKind, 3> kOperatorKindNames{
    {{OperatorKind::kScripted, "scripted"}, {OperatorKind::kReplay, "replay"}, {OperatorKind::kSimulated, "simulated"}}};
constexpr const auto& enum_names(OperatorKind) { return kOperatorKindNames; }

// Reach: paper 000's Task II (S to a target); free: Task I (move freely for the duration);
// press: paper 001's contact task (press a plate, its contact identified and rendered).
enum class TaskKind { kReach, kFree, kPress };
inline constexpr config::EnumNames<TaskKind, 3> kTaskKindNames{
    {{TaskKind::kReach, "reach"}, {TaskKind::kFree, "free"}, {TaskKind::kPress, "press"}}};
constexpr const auto& enum_names(TaskKind) { return kTaskKindNames; }

// Environment I: visual feedback only; II: regional + guidance constraints (paper 000).
enum class Environment { kI, kII };
inline constexpr config::EnumNames<Environment, 2> kEnvironmentNames{{{Environment::kI, "I"}, {Environment::kII, "II"}}};
constexpr const auto& enum_names(Environment) { return kEnvironmentNames; }

// Scene: exact surfaces sampled from MuJoCo; kinect: the rendered synthetic Kinect's cloud.
enum class CloudSource { kScene, kKinect };
inline constexpr config::EnumNames<CloudSource, 2> kCloudSourceNames{{{CloudSource::kScene, "scene"}, {CloudSource::kKinect, "kinect"}}};
constexpr const auto& enum_names(CloudSource) { return kCloudSourceNames; }

struct OperatorSettings {
  OperatorKind kind = OperatorKind::kSimulated;
  std::string profile = "experienced";  // simulated: experienced | novice
  int seed_offset = 0;                  // added to the scenario seed for the operator's draws
  op::PathFrame frame = op::PathFrame::kWorld;  // scripted/replay paths: world (base) or device frame
  std::vector<Vec3> waypoints_m;        // scripted: visited at speed_m_per_s ...
  double speed_m_per_s = 0.1;
  std::string path_file;                // ... or timed rows t, x, y, z from a CSV (scripted/replay)
  Vec3 device_start_m{0.05, 0.02, -0.025};  // stylus position at the start (device frame)
  op::OperatorFit fit;                  // simulated: the parameters fitted to unassisted trials

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("kind", kind, "operator");
    v("profile", profile, "simulated operator profile", config::Choices{{"experienced", "novice"}});
    v("seed_offset", seed_offset, "added to the scenario seed", Range{0, 1e9});
    v("frame", frame, "frame of scripted/replayed paths");
    v("waypoints_m", waypoints_m, "scripted waypoints (m)");
    v("speed_m_per_s", speed_m_per_s, "scripted speed (m/s)", Range{1e-4, 10.0});
    v("path_file", path_file, "CSV with t, x, y, z rows");
    v("device_start_m", device_start_m, "stylus start (m, device frame)");
    v("fit", fit, "simulated operator's fitted parameters");
  }
};

struct TaskSettings {
  TaskKind kind = TaskKind::kReach;
  std::string start = "S";          // site where the tool starts
  config::BodyOrPoint target{"target_T1", std::nullopt};  // body to reach or press, or a point [x, y, z] (m, base frame) to reach
  double tolerance_m = 0.02;        // reached: tool centre this close to the goal point ...
  double dwell_s = 0.3;             // ... for this long

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("kind", kind, "task");
    v("start", start, "start site");
    v("target", target, "target body, or a point [x, y, z] (m, base frame)");
    v("tolerance_m", tolerance_m, "success tolerance (m)", Range{1e-4, 1.0});
    v("dwell_s", dwell_s, "success dwell (s)", Range{0.0, 60.0});
  }
};

struct CloudSourceSettings {
  CloudSource source = CloudSource::kScene;
  double rate_hz = 30.0;          // kinect: camera and cloud update rate
  bool static_cloud = true;       // kinect: capture once at the start (the papers' static cloud)
  bool concurrent = true;         // kinect, live: process frames on their own threads (same outputs)
  int latency_frames = 2;         // kinect, live: a frame reaches the constraints this many periods after capture
  std::string kinect_config = "config/sensor/kinect_v1.yaml";  // kinect: camera, noise, pipeline
  SceneCloudSettings scene;

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("source", source, "cloud source");
    v("rate_hz", rate_hz, "camera update rate (Hz)", Range{0.1, 120.0});
    v("static_cloud", static_cloud, "capture the cloud once at the start");
    v("concurrent", concurrent, "live camera frames on their own threads (identical outputs)");
    v("latency_frames", latency_frames, "camera periods from a frame's capture to its use (frames in flight)",
      config::Range{1, 4});
    v("kinect_config", kinect_config, "synthetic Kinect pipeline settings");
    v("scene", scene, "scene-sampled cloud");
  }
};

// What the master renders of a press contact: paper 001's model-mediated force (affRLS's m̂ b̂ k̂
// on the master's own tool state: the link carries parameters, the force loop stays local) or
// direct force reflection of the slave's measured wrist force (the force itself crosses the link,
// closing a delayed force-feedback loop: the case passivity control exists for).
enum class PressFeedback { kModel, kForce };
inline constexpr config::EnumNames<PressFeedback, 2> kPressFeedbackNames{
    {{PressFeedback::kModel, "model"}, {PressFeedback::kForce, "force"}}};
constexpr const auto& enum_names(PressFeedback) { return kPressFeedbackNames; }

// Press tasks (paper 001): the MDS plate, the slave's measurements, its estimator, and how the
// rendered contact force is scaled onto the device.
struct PressSettings {
  contact::PlateSettings plate;
  contact::MeasurementSettings measurement;
  estimation::AffrlsSettings affrls;
  double press_depth_m = 0.01;       // the operator aims this far below the plate's surface
  double force_scale = 0.1;          // device N per contact N (a 30 N press feels like 3 N)
  PressFeedback feedback = PressFeedback::kModel;

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("plate", plate, "the plate's m, b, k");
    v("measurement", measurement, "slave-side sensing");
    v("affrls", affrls, "the estimator");
    v("press_depth_m", press_depth_m, "intended press depth (m)", Range{0.0, 0.1});
    v("force_scale", force_scale, "device N per contact N", Range{1e-4, 10.0});
    v("feedback", feedback, "model (affRLS's estimate rendered on the master) | force (the measured force reflected)");
  }
};

struct Scenario {
  std::string file;                      // where it was loaded from (for messages)
  std::string name;                      // file stem
  std::string scene = "scenes/workcell.xml";
  std::string arm = "config/arm_fast.yaml";
  std::string device = "geomagic_touch";
  op::MappingSettings mapping;
  OperatorSettings operator_;
  TaskSettings task;
  Environment environment = Environment::kII;
  std::string constraints_preset = "config/haptics.yaml";
  haptics::HapticsSettings haptics;      // preset + constraints.params, after overrides
  CloudSourceSettings cloud;
  PressSettings press;
  LinkSettings link;                     // the master-slave link (default ideal)
  double duration_s = 20.0;
  int seed = 1;
  bool stop_when_done = true;            // end the run once the task is reached and dwelt
  double slave_max_lag_m = 0.002;        // the slave's path target waits while the arm is further behind
  std::string expect_yaml;               // the expect: block, kept as YAML text for `check`
  FaultsModel faults;                    // the faults: block (faults.hpp), empty without one

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("scene", scene, "MJCF scene");
    v("arm", arm, "arm settings YAML");
    v("device", device, "haptic device preset", config::Choices{{"geomagic_touch", "phantom_desktop"}});
    v("mapping", mapping, "master-slave mapping (paper 000 eq. 2)");
    v("operator", operator_, "operator");
    v("task", task, "task");
    v("environment", environment, "I (visual only) or II (haptic constraints)");
    v("cloud", cloud, "point cloud source");
    v("press", press, "press task: plate, sensing, estimator, rendering");
    v("link", link, "master-slave link: delay, jitter, loss, rate, frames, passivity");
    v("duration_s", duration_s, "duration limit (s)", Range{0.001, 3600.0});
    v("seed", seed, "seed of every random source", Range{0, 2147483647});
    v("stop_when_done", stop_when_done, "stop once the task is done");
    v("slave_max_lag_m", slave_max_lag_m, "slave path-following lag bound (m)", Range{1e-4, 1.0});
  }
};

// Loads a scenario: parses the YAML, applies `overrides` (key.path=value), reads `constraints`
// (preset file, method, params merged over the preset) and keeps `expect` for checks. Paths in
// the file resolve against the source tree when not found as given.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});
// The same, from YAML text; `name` stands for the file in messages (and gives the scenario's name).
Scenario parse_scenario(const std::string& text, const std::string& name, const std::vector<std::string>& overrides = {});

}  // namespace pcavr::teleop
