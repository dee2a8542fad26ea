#pragma once
// The "static cloud" option without a camera: the environment's surfaces sampled exactly from
// the MuJoCo scene (boxes, cylinders, spheres, capsules; planes are skipped), labelled per body,
// cropped to the workspace. It stands for a perfect depth sensor: the constraint engine sees every face at
// a uniform spacing, without noise, occlusion or registration error.
#include <string>
#include <vector>

#include "cloud/depth_view.hpp"
#include "cloud/point_cloud.hpp"
#include "core/config.hpp"
#include "sim/world.hpp"

namespace pcavr::teleop {

struct SceneCloudSettings {
  double spacing_m = 0.003;                 // about a Kinect's point spacing at 1 m
  Vec3 workspace_min_m{-0.6, -0.7, -0.4};   // paper 000, section Experiment
  Vec3 workspace_max_m{0.4, 0.4, 0.2};

  template <class V>
  void visit(V& v) {
    v("spacing_m", spacing_m, "sample spacing on surfaces (m)", config::Range{5e-4, 0.05});
    v("workspace_min_m", workspace_min_m, "pass-through lower corner (m, base frame)");
    v("workspace_max_m", workspace_max_m, "pass-through upper corner (m, base frame)");
  }
};

struct SceneCloud {
  cloud::PointCloud cloud;               // base frame
  std::vector<cloud::Cluster> clusters;  // one per object body (obstacle or target)
  cloud::DepthView view;                 // a camera's frame: what it proved free (empty for the scene source)
};

// Samples every environment body's geoms. Bodies named obstacle_* and target_* become clusters
// (label = 1 + their order); the body named `target_body` is the target cluster, every other
// object an obstacle; the table, mount and marker are kLabelNone. Bodies in `exclude` (e.g. the
// task target in a contact task) are left out of the cloud. With the model cache on
// (sim/model_cache.hpp: a study worker) the last few clouds are kept, keyed by every input
// (settings, target, exclusions and the environment geoms' types, sizes and poses, byte for
// byte), and a repeated call returns a copy of the same cloud.
SceneCloud sample_scene_cloud(const sim::World& world, const SceneCloudSettings& s, const std::string& target_body,
                              const std::vector<std::string>& exclude = {});

}  // namespace pcavr::teleop
