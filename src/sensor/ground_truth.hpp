#pragma once
// Ground truth from MuJoCo for the sensor pipeline: the marker's pose, the simulated "touch the
// marker centre with the tool" measurement, per-pixel body ids and the arm's link geometry.
#include <cstdint>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "cloud/rgbd.hpp"
#include "cloud/self_filter.hpp"
#include "core/math.hpp"
#include "core/rng.hpp"

namespace pcavr::sensor {

// The ArUco marker frame (x right, y up on the printed marker, z out of the face) expressed in
// the scene's marker body frame. The shipped texture maps onto the plate so that the two agree
// up to this fixed rotation (checked by the registration test).
Mat3 aruco_in_marker_body();

// True pose of the marker frame (ArUco convention) in the base frame: the marker body's
// `marker_centre` site (the plate's top centre) rotated by aruco_in_marker_body().
// InputError if the scene has no site `marker_centre`.
Iso3 true_marker_pose_base(const mjModel* m, const mjData* d);

struct TouchError {
  double position_sigma_m = 0.0;  // per axis, Gaussian
  double yaw_sigma_rad = 0.0;     // about the marker normal
};

// The papers measure the marker's pose by touching its centre with the tool: the measured pose
// is the true one plus a seeded error (zero error with default TouchError).
Iso3 measured_marker_pose_base(const mjModel* m, const mjData* d, const TouchError& err, Rng& rng);

// Per pixel: MuJoCo body id of the geom seen (-1 background), from geom ids; in place, or a copy.
void geom_ids_to_bodies(const mjModel* m, cloud::LabelImage& ids);
cloud::LabelImage geom_to_body(const mjModel* m, const cloud::LabelImage& geom_id);

// The arm's collision/visual geoms at the current state of d (kinematics up to date) as
// primitives in the base frame, padded by margin_m (for the model-based self-filter).
// `is_arm_body` per body (sim::ArmIndex::is_arm_body).
std::vector<cloud::Primitive> arm_primitives(const mjModel* m, const mjData* d, const std::vector<bool>& is_arm_body,
                                             double margin_m);

}  // namespace pcavr::sensor
