#pragma once
// An exact shortcut in front of MuJoCo's slow narrow phase. MuJoCo 2.2 tests a cylinder against
// a box, a cylinder, a capsule or a sphere with libccd's MPR (several µs a pair), and its broad
// phase hands it every pair whose bounding spheres overlap: the table top's sphere (0.78 m) holds
// every arm link, so most of a loop tick's physics time went to MPR on pairs centimetres apart.
//
// The pre-filter projects both geoms on a few axes (the centre line, each box's face normals,
// each cylinder's or capsule's axis; the projection of a box, cylinder, capsule or sphere on an
// axis is exact) and, when the gap on one of them exceeds the pair's margin by more than
// kSlack_m, reports no contact without calling MPR. Otherwise MPR runs as before. MPR finds no
// contact between shapes that far apart, so the contacts, and every result, are the same with
// and without it.
#include <mujoco/mujoco.h>

namespace pcavr::sim {

inline constexpr double kPrefilterSlack_m = 1e-4;

// Wraps MuJoCo's collision table for the sphere-cylinder, capsule-cylinder (a dataset's capsule
// obstacle against an arm link), cylinder-cylinder and cylinder-box pairs, once per process
// (called by install_mujoco_handlers(), so by World::load).
void install_collision_prefilter();
// On (installed) or off (MuJoCo's own table), process-wide; for tests that compare the two.
void set_collision_prefilter(bool on);
// Narrow-phase calls the pre-filter answered without MPR, and those it passed on (process-wide).
struct PrefilterCounts {
  long skipped = 0, passed = 0;
};
PrefilterCounts prefilter_counts();

// The largest gap between geoms g1 and g2 (boxes, cylinders, spheres, capsules) on the
// pre-filter's axes, from the poses in `d` (m; <= 0 when the projections overlap on every axis). For tests.
double prefilter_gap_m(const mjModel* m, const mjData* d, int g1, int g2);

}  // namespace pcavr::sim
