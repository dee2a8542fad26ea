#include "sim/tracking.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace pcavr::sim {

TrackingStats run_tracking(World& world, ArmController& controller, ContactMonitor& contacts,
                           const ToolPath* path, double duration_s) {
  TrackingStats st;
  const auto t0 = std::chrono::steady_clock::now();
  const double start = world.time_s();
  const long n = std::lround(duration_s / world.timestep_s());
  const JointLimits& lim = controller.limits();
  double sum_sq = 0;
  for (long k = 0; k < n; ++k) {
    if (path) controller.set_target(path->at(world.time_s() - start));
    world.begin_step();  // kinematics, dynamics and contacts of the current state
    const VecX q = world.arm_q_rad();
    const VecX qd = world.arm_qd_rad_per_s();
    for (int i = 0; i < kArmDof; ++i) {
      st.max_velocity_ratio = std::max(st.max_velocity_ratio, std::abs(qd[i]) / lim.velocity_rad_per_s[i]);
      st.max_limit_excess_rad = std::max({st.max_limit_excess_rad, lim.lower_rad[i] - q[i], q[i] - lim.upper_rad[i]});
    }
    const double err = (world.tcp_position_m() - controller.target_m()).norm();
    sum_sq += err * err;
    st.max_error_m = std::max(st.max_error_m, err);
    st.final_error_m = err;
    controller.update(world);
    world.end_step();
    contacts.update(world);
    ++st.steps;
  }
  st.sim_s = world.time_s() - start;
  st.rms_error_m = st.steps ? std::sqrt(sum_sq / static_cast<double>(st.steps)) : 0.0;
  st.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return st;
}

}  // namespace pcavr::sim
