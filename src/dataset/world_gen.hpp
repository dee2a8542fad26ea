#pragma once
// Domain randomisation of the work cell: one world per episode, drawn from the spec's ranges with
// the episode's own seed, written as a self-contained MJCF (the scene's includes inlined). The
// obstacles keep their hue classes (red 0 deg, green 120 deg, blue 240 deg, within the jitter),
// so the hue segmentation still finds them; the table stays unsaturated. A world that is
// infeasible (objects overlapping, a target out of reach or under an obstacle, an obstacle
// through the arm's start pose) is redrawn with the next attempt's stream, and counted.
#include <cstdint>
#include <string>
#include <vector>

#include "core/json.hpp"
#include "core/math.hpp"
#include "dataset/spec.hpp"

namespace pcavr::dataset {

struct ObstacleDraw {
  std::string body;          // obstacle_red | obstacle_green | obstacle_blue
  double class_hue_deg = 0;  // 0, 120, 240
  bool kept = true;
  Vec3 pos_m = Vec3::Zero();  // body centre, base frame
  double yaw_rad = 0;
  double size_scale = 1;
  Vec3 hsv{0, 1, 1};          // hue (deg), saturation, value
  std::string type = "box";   // geom type (box | cylinder | sphere | capsule)
  // Geom size before the scale: box half sizes; cylinder radius, half height; sphere radius;
  // capsule radius, half length of its (vertical) axis segment.
  Vec3 size_m = Vec3::Zero();
  // Radius of the footprint on the table and the top's height (base frame), as drawn.
  double footprint_m() const;
  double half_height_m() const;
  double top_m() const { return pos_m.z() + half_height_m(); }
};

struct WorldDraw {
  std::vector<ObstacleDraw> obstacles;
  std::vector<std::pair<std::string, Vec3>> targets_m;  // target body -> centre (base frame)
  Vec3 table_hsv{30, 0.2, 0.6};
  double table_contrast = 0;    // value difference of the table texture's checker squares
  Vec3 light_pos_m = Vec3::Zero();
  double light_diffuse = 0.7;
  Vec3 camera_pos_m = Vec3::Zero();
  double camera_tilt_rad = 0, camera_pan_rad = 0;  // about the camera's own x and y axes
  Vec3 start_m = Vec3::Zero();  // site S
  double kinect_noise_scale = 1.0;
  // Press scenes (a body `plate` on the slide joint `plate_joint`): the plate's m, b, k (paper 001
  // eq. 14), its top face's height (base frame) and its horizontal offset.
  bool has_plate = false;
  double plate_mass_kg = 0, plate_damping_Ns_per_m = 0, plate_stiffness_N_per_m = 0;
  double plate_top_m = 0;
  Vec3 plate_pos_m = Vec3::Zero();     // the plate body's position (base frame), as drawn
  Vec3 plate_offset_m = Vec3::Zero();  // x, y from the scene's place (its support and the start S moved with it)
  int redraws = 0;              // infeasible draws before this one
};

struct GeneratedWorld {
  WorldDraw draw;
  std::string mjcf;  // self-contained MJCF text (textures from textures/ beside the file)
};

// The nominal world of the scene (no randomisation): the values the scene file holds. The
// obstacles (red, green, blue) are all there or none (the press task's contact cell has none).
WorldDraw nominal_world(const std::string& scene_path);
// One draw of attempt `attempt` (each attempt its own stream of world_seed).
WorldDraw draw_world(const Randomization& r, const WorldDraw& nominal, std::uint64_t world_seed, int attempt);
// "" when feasible, else why not (geometry only; MuJoCo's start-pose check is in generate_world).
std::string infeasibility(const Randomization& r, const WorldDraw& w);
// The scene's MJCF with the draw applied and its includes inlined.
std::string world_mjcf(const std::string& scene_path, const WorldDraw& w);
// Draws until feasible (geometry and the arm's home pose free of contacts). Throws RuntimeError
// after max_redraws. With randomisation disabled: the nominal world. `work_dir` holds each
// candidate's MJCF while MuJoCo checks it (removed again).
GeneratedWorld generate_world(const DatasetSpec& spec, const std::string& scene_path, std::uint64_t world_seed,
                              const std::string& work_dir);

Json draw_json(const WorldDraw& w);

// Colour conversion for the draws (hue in degrees, s and v in [0, 1]).
Vec3 hsv_to_rgb(const Vec3& hsv);

}  // namespace pcavr::dataset
