#pragma once
// Slave stage: the proxy's route -> the path follower -> the arm controller -> MuJoCo physics.
// A physics step is split as MuJoCo splits it: slave_begin() computes the state's kinematics and
// contacts (what the camera and a task's contact sensing read), slave_end() gives the controller
// its target and integrates.
#include <memory>

#include "sim/rig.hpp"
#include "teleop/path_follower.hpp"
#include "teleop/scenario.hpp"

namespace pcavr::teleop {

struct SlaveModel {
  Quat q_tool = Quat::Identity();  // tool orientation held throughout (base frame)
  int target_body = -1;            // the task's target: touching it is no collision
  double dt_s = 0.001;
};

struct SlaveState {
  std::unique_ptr<sim::Rig> rig;  // world, arm controller, contact monitor
  PathFollower follower;
  Vec3 route_m = Vec3::Zero();       // the route point given to the follower (low-passed in contact)
  Vec3 v_ff_m_per_s = Vec3::Zero();  // low-passed velocity feed-forward (base frame)
};

struct SlaveOutput {
  Vec3 target_m = Vec3::Zero();  // what the controller was given (base frame)
  bool collision = false;        // the arm touches the environment, the target excluded
};

// Loads the scenario's rig (its physics timestep must be the haptic tick).
std::unique_ptr<sim::Rig> load_rig(const Scenario& sc);
SlaveModel make_slave_model(const Scenario& sc, const sim::Rig& rig, const Quat& q_tool);
SlaveState make_slave_state(const Scenario& sc, std::unique_ptr<sim::Rig> rig);

// Kinematics and contacts of the current state; returns the slave tool centre (base frame, m).
Vec3 slave_begin(SlaveState& state);
// The route point of this tick (the proxy) -> follower -> controller -> integration -> contact
// bookkeeping. The route moves in encoder steps (0.055 mm x K at the stylus): while the arm
// touches anything, the follower is given the route through a 30 ms low-pass, and its velocity
// feed-forward always goes through a 10 ms one, so that a step commanded to a stiff arm against
// a stiff contact does not make it hammer.
SlaveOutput slave_end(const SlaveModel& model, SlaveState& state, const Vec3& route_base_m);

}  // namespace pcavr::teleop
