#pragma once
// The closed loop in simulated time, in MuJoCo's and Drake's manner: an immutable LoopModel
// built once from the scenario, a plain LoopState, and step(), which advances one haptic tick
// (1 ms) through the stages in the order of the data:
//
//   master       operator -> device -> mapping (paper 000 eq. 2) -> HIP
//   constraints  HIP + latest cloud -> constraint engine -> proxy, device force
//   slave_begin  MuJoCo's kinematics and contacts of the current state
//   sensing      live camera: a frame delivered (re-indexing the constraints), the next captured
//   task         a task that renders a contact (press) replaces the constraints' force
//   slave_end    route -> path follower -> arm controller -> physics integration, collisions
//   metrics      success dwell, tracking, forces, jitter
//   recording    trajectory row, video frame
//
// Deterministic and single-threaded but for the camera's workers, whose frames arrive at fixed
// simulated times (docs/architecture.md).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "teleop/constraints.hpp"
#include "teleop/fault_stage.hpp"
#include "teleop/master.hpp"
#include "teleop/metrics.hpp"
#include "teleop/recording.hpp"
#include "teleop/scenario.hpp"
#include "teleop/sensing.hpp"
#include "teleop/slave.hpp"
#include "teleop/task.hpp"

namespace pcavr::teleop {

struct RunOptions {
  bool record = true;      // keep the 1 kHz trajectory
  bool realtime = false;   // pace ticks to the wall clock and count missed deadlines
  std::function<void(double t_s, double duration_s)> progress;  // called every 0.1 s simulated
  std::string video_path;  // non-empty: render the run to this .mp4 (30 fps, overlays)
  bool wrist_sensor = false;  // keep the wrist F/T sensor on for a reader outside the loop (datasets)
};

struct LoopModel {
  Scenario scenario;
  double dt_s = 0.001;
  long ticks = 0;                  // duration limit
  bool stop_when_done = true;
  Vec3 start_m = Vec3::Zero();     // slave tool at the start (base frame)
  MasterModel master;
  ConstraintsModel constraints;
  SensingModel sensing;
  SlaveModel slave;
  RecordingModel recording;
  FaultsModel faults;              // injected faults (faults.hpp); empty: none
};

struct LoopState {
  long tick = 0;                   // ticks done
  bool done = false;               // the task is finished or the duration is over
  MasterState master;
  ConstraintsState constraints;
  SensingState sensing;
  std::unique_ptr<Task> task;
  SlaveState slave;
  MetricsState metrics;
  RecordingState recording;
  TickRecord last;                 // the latest tick's signals (f_contact_N only when recorded)
  FaultsState faults;              // what the faults did, the force health, MuJoCo's warnings
};

struct Loop {
  LoopModel model;
  LoopState state;
};

// Builds the model and the initial state: loads the rig, settles the tool at the start site,
// captures the first cloud, indexes the constraints, creates the task and the operator.
Loop make_loop(const Scenario& scenario, const RunOptions& options = {});
// One haptic tick.
void step(const LoopModel& model, LoopState& state);

struct RunResult {
  RunMetrics metrics;
  std::vector<TickRecord> trajectory;
  std::vector<sim::CollisionEvent> events;
  Vec3 goal_m = Vec3::Zero();      // the point to reach (base frame)
  Vec3 start_m = Vec3::Zero();
  cloud::DepthView view;           // the last camera frame's seen-free view (kinect source; else empty)
  FaultsModel faults;              // the schedule, each fault's record and the force health
  std::vector<FaultRecord> fault_records;
  ForceHealth force_health;
};

// The run's result from the state after the last step (closes the video).
RunResult finish_run(const LoopModel& model, LoopState& state, double wall_s);

// make_loop, step until done (paced to the wall clock with options.realtime), finish_run.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options = {});

}  // namespace pcavr::teleop
