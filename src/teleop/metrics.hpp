#pragma once
// Metrics stage: what a run is judged by -- collisions, tracking, forces, guidance jitter --
// accumulated tick by tick, and the summary numbers of metrics.json at the end. Success (reached,
// time to target) is the task's rule; the metrics take it from the task.
#include <vector>

#include "core/math.hpp"
#include "sim/contact_monitor.hpp"

namespace pcavr::teleop {

struct RunMetrics {
  bool reached = false;
  double time_to_target_s = -1;     // slave tool centre within tolerance of the goal (start of the dwell)
  double proxy_time_to_target_s = -1;  // the same for the proxy (the virtual robot the operator sees): the operator's time
  double operator_done_s = -1;      // when the operator first judged the task done (end of its own dwell)
  int collisions = 0;               // collision events of the tool (probe), the task's target excluded
  double max_penetration_m = 0;     // deepest MuJoCo penetration in those events
  int link_collisions = 0;          // collision events of the other arm links (wrist, sensor, ...)
  double max_force_N = 0;           // largest force the device rendered
  double path_length_m = 0;         // slave tool centre
  double max_tracking_error_m = 0;  // slave tool centre to the target the path follower gave the arm
  double max_slave_lag_m = 0;       // slave tool centre to the newest proxy (the route it still has to go)
  double guidance_jitter_N = 0;     // rms per-tick change of the rendered guidance force
  long missed_deadlines = 0;        // --realtime: ticks that finished after their wall-clock deadline
  double duration_s = 0;            // simulated time run
  double wall_s = 0;
  int submovements = 0;             // simulated operator: corrective submovements planned
  double primary_reach_s = -1;      // simulated operator: when its primary reach along the planned route ended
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
  // The master-slave link (teleop/link.hpp; slave units): the lower of the two passivity
  // observers' minima (J), the energy the passivity controllers dissipated (J) and the ticks they
  // acted, the slave route's largest drift from the proxy it was sent (m), and a press contact's
  // stability: the slave tool's rms speed once the first contact settled (m/s; a stable press holds
  // still).
  double passivity_energy_min_J = 0;
  double passivity_dissipated_J = 0;
  long passivity_pc_ticks = 0;
  double link_drift_max_m = 0;
  double link_drift_final_m = 0;       // ... and at the end (what drift compensation took back shows here)
  double press_speed_rms_m_per_s = 0;
};

// One tick's signals, as metrics see them (base frame, m, N).
struct MetricsInput {
  Vec3 ree_m = Vec3::Zero();            // slave tool centre (before this tick's integration)
  Vec3 proxy_m = Vec3::Zero();
  Vec3 slave_target_m = Vec3::Zero();   // what the controller was given this tick
  Vec3 f_device_N = Vec3::Zero();       // the force the device renders
  Vec3 guidance_N = Vec3::Zero();       // the guidance force of the engine's output stage (smoothed)
  bool rendering_contact = false;  // a task's rendered contact replaced the constraints' force
};

struct MetricsState {
  RunMetrics m;
  long ticks = 0;
  Vec3 prev_ree_m = Vec3::Zero(), prev_slave_target_m = Vec3::Zero(), prev_guidance_N = Vec3::Zero();
  double jitter_sq_N2 = 0;
};

MetricsState make_metrics_state(const Vec3& start_m);
void metrics_step(MetricsState& state, const MetricsInput& in);
// The per-run numbers from the state and the slave's collision events (the target's excluded):
// tool events count as collisions, those of other links apart. Returns the events kept.
std::vector<sim::CollisionEvent> finish_metrics(MetricsState& state, const std::vector<sim::CollisionEvent>& events,
                                                const std::string& target_body);

}  // namespace pcavr::teleop
