#include "sim/arm_chain_view.hpp"

namespace pcavr::sim {

std::optional<mjModel> arm_chain_view(const mjModel* m, const ArmIndex& arm) {
  if (arm.base_body <= 0 || arm.tcp_site < 0) return std::nullopt;
  const int root = m->body_rootid[arm.base_body];
  int nbody = 0;  // one past the last body of the arm's tree
  for (int b = 1; b < m->nbody; ++b)
    if (m->body_rootid[b] == root) nbody = b + 1;
  // mj_comPos maps every dof: each must belong to a body the view computes.
  for (int j = 0; j < m->nv; ++j)
    if (m->dof_bodyid[j] >= nbody) return std::nullopt;
  for (int s = 0; s <= arm.tcp_site; ++s)
    if (m->site_bodyid[s] >= nbody) return std::nullopt;
  mjModel view = *m;
  view.nbody = nbody;
  view.ngeom = 0;
  view.nsite = arm.tcp_site + 1;
  return view;
}

}  // namespace pcavr::sim
