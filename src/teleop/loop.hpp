#pragma once
// The closed loop in simulated time, deterministic and single-threaded: every 1 ms tick the
// operator acts on the device, the device position maps to the HIP (paper 000 eq. 2), the
// constraint engine turns HIP and cloud into the proxy and the device force (Environment II;
// in Environment I the proxy is the HIP and the operator feels nothing), the arm controller
// drives the slave tool towards the proxy and MuJoCo steps the physics. Metrics and a 1 kHz
// trajectory come out.
#include <functional>
#include <string>
#include <vector>

#include "sim/contact_monitor.hpp"
#include "teleop/scenario.hpp"

namespace pcavr::teleop {

// One row of trajectory.csv (base frame, metres, newtons).
struct TickRecord {
  double t_s = 0;
  Vec3 hip_m, proxy_m, ree_m;
  Vec3 f_regional_N, f_attractive_N, f_repulsive_N, f_device_N, f_contact_N;
  bool in_contact = false;  // the constraint engine holds the proxy on a surface
  bool collision = false;   // the slave arm touches the environment (MuJoCo contact)
};

struct RunMetrics {
  bool reached = false;
  double time_to_target_s = -1;     // slave tool centre within tolerance of the goal (start of the dwell)
  double proxy_time_to_target_s = -1;  // the same for the proxy (the virtual robot the operator sees)
  int collisions = 0;               // collision events of the tool (probe), the task's target excluded
  double max_penetration_m = 0;     // deepest MuJoCo penetration in those events
  int link_collisions = 0;          // collision events of the other arm links (wrist, sensor, ...)
  double max_force_N = 0;           // largest device force commanded
  double path_length_m = 0;         // slave tool centre
  double max_tracking_error_m = 0;  // slave tool centre to the target the path follower gave the arm
  double max_slave_lag_m = 0;       // slave tool centre to the newest proxy (the route it still has to go)
  double guidance_jitter_N = 0;     // rms per-tick change of the rendered guidance force
  long missed_deadlines = 0;        // --realtime: ticks that finished after their wall-clock deadline
  double duration_s = 0;            // simulated time run
  double wall_s = 0;
  int submovements = 0;             // simulated operator: corrective submovements planned
  double hand_effort_Ns = 0;        // simulated operator: integral of |hand force|
  double final_distance_m = 0;      // slave tool centre to the goal at the end
  std::size_t cloud_points = 0;
  long camera_frames = 0;           // live Kinect frames delivered after the first (each latency_frames periods after its capture)
  // Press tasks: contact onset from the force, rendered vs true contact force (contact units),
  // affRLS's stiffness at the end against the plate's.
  double contact_onset_s = -1;
  double rendered_force_rms_error_N = 0;
  double k_hat_N_per_m = 0;
  double k_true_N_per_m = 0;
};

struct RunOptions {
  bool record = true;      // keep the 1 kHz trajectory
  bool realtime = false;   // pace ticks to the wall clock and count missed deadlines
  std::function<void(double t_s, double duration_s)> progress;  // called every 0.1 s simulated
  std::string video_path;  // non-empty: render the run to this .mp4 (30 fps, overlays)
};

struct RunResult {
  RunMetrics metrics;
  std::vector<TickRecord> trajectory;
  std::vector<sim::CollisionEvent> events;
  Vec3 goal_m = Vec3::Zero();      // the point to reach (base frame)
  Vec3 start_m = Vec3::Zero();
};

RunResult run_scenario(const Scenario& scenario, const RunOptions& options = {});

// The goal point of a reach task: the target's top face centre, raised by the tool radius plus
// 2 mm (where the probe rests on it). Throws InputError naming the scenario if the body is
// missing from the scene.
Vec3 goal_point(const sim::World& world, const std::string& target_body, double tool_radius_m, const std::string& where);

}  // namespace pcavr::teleop
