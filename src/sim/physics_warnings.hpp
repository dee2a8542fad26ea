#pragma once
// MuJoCo's warnings (mjData::warning, mjtWarning) read after each physics step. MuJoCo keeps
// stepping after most of them -- it drops the contacts or constraints that do not fit, or resets
// the whole state on a bad qpos/qvel/qacc -- so a run would go on with garbage. The fatal ones
// stop the run with a PhysicsError naming the warning and the simulated time.
#include <array>
#include <string>

#include <mujoco/mujoco.h>

namespace pcavr::sim {

struct PhysicsWarnings {
  std::array<int, mjNWARNING> seen{};  // MuJoCo's counters at the last check
  long total = 0;                      // warnings of any type seen in the run
};

// MuJoCo's name of a warning type and what it means.
std::string warning_name(int type);
// True for the warnings a run must not continue after (all but INERTIA and VGEOMFULL).
bool warning_is_fatal(int type);
// Counts the warnings raised since the last call; throws PhysicsError (naming the first fatal
// one, its count and t_s) when any fatal counter grew. MuJoCo's reset of a bad state clears the
// counters: a counter below the last one seen counts as new.
void check_physics_warnings(const mjData* d, PhysicsWarnings& w, double t_s);

}  // namespace pcavr::sim
