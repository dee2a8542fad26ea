#pragma once
// Turns the arm's URDF into the MJCF fragment the scenes include (models/lwa4d.xml).
//
// MuJoCo's own compiler reads the URDF (kinematics, inertials, limits, primitive geometry); its
// saved MJCF is then completed with what URDF cannot say: collision classes (the arm collides
// with the environment, never with itself or the world-fixed pedestal), joint armature (the
// reflected rotor inertia of the harmonic-drive modules), geom names, and the sites the
// controller and the wrist force/torque sensor attach to. The result is committed, and a test
// regenerates it and compares, so the two files never drift apart.
#include <string>

namespace pcavr::sim {

// Contact bits: environment geoms are contype=1 conaffinity=2, arm geoms contype=2
// conaffinity=1, so arm-environment pairs collide and arm-arm / environment-environment do not.
inline constexpr int kEnvContype = 1;
inline constexpr int kEnvConaffinity = 2;
inline constexpr int kArmContype = 2;
inline constexpr int kArmConaffinity = 1;

// Returns the MJCF text for the URDF at `urdf_path`; throws InputError with MuJoCo's message if
// MuJoCo cannot compile it.
std::string urdf_to_mjcf(const std::string& urdf_path);

}  // namespace pcavr::sim
