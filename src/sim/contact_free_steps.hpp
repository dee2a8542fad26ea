#pragma once
// Steps on which the arm cannot touch anything, so MuJoCo's collision detection is skipped there.
// The collision detector's broad phase is most of a free-space step's physics. It has a fixed cost
// every step: the sweep axis from the geoms' covariance (mju_eig3) and two sorts.
//
// After a step whose collision detection ran, each arm geom gets a budget. The budget is a lower
// bound on the geom's distance to every geom it may collide with, less the pair's margin and a
// slack. The bounds:
//   - the separating-axis gap of collision_prefilter, for boxes, cylinders, spheres and capsules;
//   - the distance to a plane's half-space;
//   - otherwise the bounding spheres.
// A hinge turned by dq moves every point of a geom by at most |dq| x R. R is the length of the
// kinematic chain from the joint's anchor to the geom's farthest point, the same in every posture.
// So at joint positions q, a geom has moved at most sum_j |q_j - q_ref_j| R_j from where its budget
// was taken. While that stays below the budget for every arm geom, no pair can be within its margin.
// MuJoCo would then find no contact, and the step runs with mjDSBL_CONTACT. The contacts and every
// result are the same as with the detector run. The bound is between two postures, not
// incremental: resets and set states need no care.
//
// It serves only scenes where the arm is the only thing that moves: every collidable geom off the
// arm is welded to the world, the arm's joints are hinges, and there are no mocap bodies or
// overridden contact margins. Elsewhere it stays off.
#include <mujoco/mujoco.h>

#include <array>
#include <vector>

namespace pcavr::sim {

struct ArmIndex;

inline constexpr double kContactFreeSlack_m = 1e-4;

class ContactFreeSteps {
 public:
  ContactFreeSteps() = default;  // off
  ContactFreeSteps(const mjModel* m, const ArmIndex& arm);

  bool enabled() const { return enabled_; }
  // Before mj_step1, at d->qpos: true when no arm geom can be within a pair's margin (the step
  // may skip the detector).
  bool before_step(const mjModel* m, const mjData* d);
  // After an mj_step1 that ran the detector (d's poses are at d->qpos): the budgets, taken anew
  // unless the last ones ran out within a few steps (then only after some more steps: the arm is
  // at or near a contact).
  void after_detection(const mjModel* m, const mjData* d);
  long steps_without_detection() const { return skipped_; }

 private:
  struct ArmGeom {
    int geom = -1;
    std::array<double, 7> reach_m{};  // R_j per arm joint (0: the joint does not move it)
    std::vector<int> others;          // geoms it may collide with
    double budget_m = -1.0;
  };
  void take_reaches(const mjModel* m, const mjData* d);

  bool enabled_ = false;
  bool reach_known_ = false;
  bool has_budget_ = false;
  std::array<int, 7> joint_{};
  std::array<int, 7> qpos_adr_{};
  std::array<double, 7> q_ref_rad_{};
  std::vector<ArmGeom> geoms_;
  int steps_since_budget_ = 0;
  long skipped_ = 0;
  int wait_steps_ = 0;  // detector runs left before the budgets are taken again
};

// On (the default) or off, process-wide; for tests that compare the two.
void set_contact_free_steps(bool on);
bool contact_free_steps_on();

}  // namespace pcavr::sim
