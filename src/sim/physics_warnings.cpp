#include "sim/physics_warnings.hpp"

#include "core/error.hpp"
#include "core/json.hpp"

namespace pcavr::sim {

std::string warning_name(int type) {
  switch (type) {
    case mjWARN_INERTIA: return "mjWARN_INERTIA (near-singular inertia matrix)";
    case mjWARN_CONTACTFULL: return "mjWARN_CONTACTFULL (too many contacts: the contact buffer is full)";
    case mjWARN_CNSTRFULL: return "mjWARN_CNSTRFULL (too many constraints: the constraint buffer is full)";
    case mjWARN_VGEOMFULL: return "mjWARN_VGEOMFULL (too many visual geoms)";
    case mjWARN_BADQPOS: return "mjWARN_BADQPOS (bad number in qpos: MuJoCo reset the state)";
    case mjWARN_BADQVEL: return "mjWARN_BADQVEL (bad number in qvel: MuJoCo reset the state)";
    case mjWARN_BADQACC: return "mjWARN_BADQACC (bad number in qacc: MuJoCo reset the state)";
    case mjWARN_BADCTRL: return "mjWARN_BADCTRL (bad number in ctrl: MuJoCo zeroed the controls)";
    default: return "MuJoCo warning " + std::to_string(type);
  }
}

bool warning_is_fatal(int type) { return type != mjWARN_INERTIA && type != mjWARN_VGEOMFULL; }

void check_physics_warnings(const mjData* d, PhysicsWarnings& w, double t_s) {
  int fatal = -1;
  for (int i = 0; i < mjNWARNING; ++i) {
    const int n = d->warning[i].number;
    const int added = n >= w.seen[i] ? n - w.seen[i] : n;
    w.seen[i] = n;
    if (added <= 0) continue;
    w.total += added;
    if (fatal < 0 && warning_is_fatal(i)) fatal = i;
  }
  if (fatal >= 0)
    throw PhysicsError("MuJoCo warning " + warning_name(fatal) + " at t = " + format_double(t_s) +
                           " s (info " + std::to_string(d->warning[fatal].lastinfo) + "): the run is stopped", t_s);
}

}  // namespace pcavr::sim
