#pragma once
// The closed loop in simulated time, in MuJoCo's and Drake's manner: an immutable LoopModel
// built once from the scenario, a plain LoopState, and step(), which advances one haptic tick
// (1 ms) through the stages in the order of the data:
//
//   master       operator -> device -> mapping (paper 000 eq. 2) -> HIP
//   constraints  HIP + the master's cloud -> constraint engine -> proxy, device force
//   slave_begin  MuJoCo's kinematics and contacts of the current state
//   sensing      live camera: a processed frame sent to the master, the next captured
//   task sense   the slave's contact measurement (press: F/T, onset, affRLS)
//   link         slave -> master: state, contact feedback, frames (a frame that arrives
//                re-indexes the constraints)
//   task render  a task that renders a contact (press) replaces the constraints' force,
//                from the feedback as received; passivity control; the device's limits
//   link         master -> slave: the proxy (the slave's route), the HIP
//   slave_end    route -> path follower -> arm controller -> physics integration, collisions
//   metrics      success dwell, tracking, forces, jitter
//   recording    trajectory row, video frame
//
// The master side (operator, device, constraints, rendering) and the slave side (arm, sensors,
// contact identification) share nothing but the link's messages (teleop/link.hpp); with the
// default ideal link they arrive in the tick they were sent.
//
// Deterministic and single-threaded but for the camera's workers, whose frames arrive at fixed
// simulated times (docs/architecture.md).
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "teleop/constraints.hpp"
#include "teleop/link.hpp"
#include "teleop/fault_stage.hpp"
#include "teleop/master.hpp"
#include "teleop/metrics.hpp"
#include "teleop/recording.hpp"
#include "teleop/scenario.hpp"
#include "teleop/sensing.hpp"
#include "teleop/slave.hpp"
#include "teleop/task.hpp"
#include "teleop/udp_metrics.hpp"

namespace pcavr::teleop {

struct RunOptions {
  bool record = true;      // keep the 1 kHz trajectory
  bool realtime = false;   // pace ticks to the wall clock and count missed deadlines
  std::function<void(double t_s, double duration_s)> progress;  // called every 0.1 s simulated
  std::string video_path;  // non-empty: render the run to this .mp4 (30 fps, overlays)
  std::string trajectory_path;  // non-empty: stream the 1 kHz rows to this CSV instead of keeping them
  bool interruptible = false;  // a SIGINT/SIGTERM (core/interrupt.hpp) stops the run with Interrupted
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
  LinkModel link;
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
  LinkState link;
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

// The halves of step() that are the slave's own, for a slave whose master is elsewhere (the UDP
// slave, teleop/udp_slave.hpp) and for step() itself.
struct SlaveSensed {
  Vec3 ree_base_m = Vec3::Zero();      // slave tool centre before this tick's integration
  Vec3 f_wrist_base_N = Vec3::Zero();  // wrist F/T contact force (zero with the sensor off)
  ContactFeedback contact;             // the task's contact measurement
};
// Kinematics and contacts, the camera (its processed frame offered to the link's frame path when
// `offer_frames`, else dropped), the task's contact measurement.
SlaveSensed slave_sense(const LoopModel& model, LoopState& state, bool offer_frames);
// What the end of a tick books: the task's success, metrics, the trajectory row and video frame.
struct TickEnd {
  Vec3 hip_base_m;
  const haptics::TickOutput& out;  // proxy and forces as the master had them
  Vec3 ree_base_m;
  SlaveOutput slave;
  bool rendering = false;          // a task rendered a contact
  bool master_done = false;        // the operator considers the task done
};
// Books the tick, advances it and decides whether the run is done.
void end_tick(const LoopModel& model, LoopState& state, const TickEnd& end);
// Paces a loop to the wall clock from `wall0`: sleeps until tick `ticks_done`'s deadline, or
// returns true when it is already past.
bool missed_deadline(std::chrono::steady_clock::time_point wall0, long ticks_done, double dt_s);

struct RunResult {
  RunMetrics metrics;
  std::vector<TickRecord> trajectory;  // empty when the rows were streamed to trajectory_file
  std::string trajectory_file;         // RunOptions::trajectory_path, written whole at the end
  std::vector<sim::CollisionEvent> events;
  Vec3 goal_m = Vec3::Zero();      // the point to reach (base frame)
  Vec3 start_m = Vec3::Zero();
  cloud::DepthView view;           // the last camera frame's seen-free view (kinect source; else empty)
  LinkMetrics link;                // what the link and passivity control did
  std::optional<UdpRunMetrics> udp;  // a run whose master was a UDP peer (teleop/udp_slave.hpp)
  FaultsModel faults;              // the schedule, each fault's record and the force health
  std::vector<FaultRecord> fault_records;
  ForceHealth force_health;
};

// The run's result from the state after the last step (closes the video).
RunResult finish_run(const LoopModel& model, LoopState& state, double wall_s);

// make_loop, step until done (paced to the wall clock with options.realtime), finish_run.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options = {});

}  // namespace pcavr::teleop
