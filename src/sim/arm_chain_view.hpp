#pragma once
// The part of a scene's model the arm controller's reference kinematics needs: a shallow copy of
// the mjModel (sharing its arrays) whose body count stops after the arm's last body, with no
// geoms and the sites up to the TCP. mj_kinematics and mj_comPos loop over bodies, geoms and
// sites in id order and each body depends only on its parents (ids below its own), so on the
// view they compute the world, the arm's chain, its sites up to the TCP and every dof's cdof
// with the same operations as on the whole model: the same numbers, bit for bit, without the
// static work cell bodies and the geoms the reference never reads (mj_jacSite reads only cdof,
// subtree_com of the arm's root and the site).
#include <mujoco/mujoco.h>

#include <optional>

#include "sim/world.hpp"

namespace pcavr::sim {

// The view, or nothing when the scene is not laid out for it (a body after the arm's subtree
// that carries a dof, or the TCP's site after a site of such a body): callers then use `m`.
// Valid while `m` is.
std::optional<mjModel> arm_chain_view(const mjModel* m, const ArmIndex& arm);

}  // namespace pcavr::sim
