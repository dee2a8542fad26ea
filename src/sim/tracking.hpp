#pragma once
// The plain simulation loop of `pcavr sim`: physics at the scene's timestep, the controller
// tracking a scripted tool path (or holding the start pose), contact events recorded.
#include <vector>

#include "core/tool_path.hpp"
#include "sim/arm_controller.hpp"
#include "sim/contact_monitor.hpp"
#include "sim/world.hpp"

namespace pcavr::sim {

struct TrackingStats {
  long steps = 0;
  double sim_s = 0;
  double wall_s = 0;
  double rms_error_m = 0;          // tool centre point vs the path's position, over all steps
  double max_error_m = 0;
  double final_error_m = 0;
  double max_velocity_ratio = 0;   // max over steps and joints of |q̇| / velocity limit
  double max_limit_excess_rad = 0; // how far any joint went past its position limit (0 = never)
};

// Steps for `duration_s` simulated seconds. With a path, the target at time t is path->at(t);
// without one, the controller keeps its current target.
TrackingStats run_tracking(World& world, ArmController& controller, ContactMonitor& contacts,
                           const ToolPath* path, double duration_s);

}  // namespace pcavr::sim
