#pragma once
// One synthetic Kinect frame through the papers' cloud pipeline, with ground truth beside it:
// render (RGB, clean depth, true segmentation) -> Kinect noise -> hole filling -> marker
// registration (eq. (1)) -> organised cloud -> pass-through -> 5x5x5 median -> hue segmentation -> base-frame cloud ->
// self-filter -> checks against MuJoCo (registration error, per-object IoU, self-filter residual).
#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cloud/depth_view.hpp"
#include "cloud/hole_fill.hpp"
#include "cloud/hue_segmentation.hpp"
#include "cloud/marker_registration.hpp"
#include "cloud/organized_cloud.hpp"
#include "cloud/self_filter.hpp"
#include "core/config.hpp"
#include "sensor/depth_faults.hpp"
#include "sensor/ground_truth.hpp"
#include "sensor/kinect_noise.hpp"
#include "sensor/renderer.hpp"
#include "sim/world.hpp"

namespace pcavr::sensor {

// Hue classes in YAML as parallel lists (paper 000: obstacles by colour, the target by colour).
struct SegmentationSettings {
  std::vector<std::string> classes{"red", "green", "blue", "yellow"};
  std::vector<double> hue_deg{0, 120, 235, 55};
  std::vector<double> tolerance_deg{15, 20, 20, 10};
  std::vector<std::string> target_classes{"yellow"};
  double min_saturation = 0.55;
  double min_value = 0.08;
  double connect_m = 0.015;
  int min_points = 30;

  template <class V>
  void visit(V& v) {
    v("classes", classes, "hue class names");
    v("hue_deg", hue_deg, "class centre hues (deg), one per class");
    v("tolerance_deg", tolerance_deg, "half-widths of the hue classes (deg), one per class");
    v("target_classes", target_classes, "classes that are targets (the others are obstacles)");
    v("min_saturation", min_saturation, "pixels below have no class (table, floor, arm)", config::Range{0.0, 1.0});
    v("min_value", min_value, "pixels darker than this have no class", config::Range{0.0, 1.0});
    v("connect_m", connect_m, "3-D gap that still joins neighbouring pixels (m)", config::Range{1e-4, 1.0});
    v("min_points", min_points, "smaller clusters are dropped", config::Range{1, 1000000});
  }
  // InputError (naming `where`) when the lists differ in length or a target is not a class.
  cloud::HueSegmentationSettings to_cloud(const std::string& where) const;
};

struct PipelineSettings {
  KinectSettings kinect;
  cloud::HoleFillSettings hole_fill;  // small holes of the noisy depth, filled before the cloud
  Vec3 workspace_min_base_m{-0.6, -0.7, -0.4};  // paper workspace (pass-through box)
  Vec3 workspace_max_base_m{0.4, 0.4, 0.2};
  double median_bin_m = 0.01;        // depth bin of the 5x5x5 median (window +-2.5 bins)
  int median_min_support = 5;
  int threads = 2;                   // noise and median rows split over threads (same result)
  std::string self_filter = "model";  // which self-filter is applied to the output cloud
  double self_filter_margin_m = 0.02;  // padding of the arm's link geometry
  double touch_sigma_m = 0.0;          // error of the simulated marker touch (per axis)
  double touch_yaw_sigma_deg = 0.0;
  bool refine_marker_with_depth = false;  // depth-plane refinement: for clean depth only (docs/sensor.md, "What each stage does")
  double marker_side_m = 0.100;
  int marker_id = 0;
  SegmentationSettings segmentation;
  // Every frame: the checks against MuJoCo (segmentation render, per-object IoU, both
  // self-filters' counts) and a fresh marker detection. Off (the closed loop, which uses only the
  // cloud), the camera is registered on the first frame and the checks are skipped.
  bool ground_truth = true;
  // Not a file setting: whether the caller uses the frame's seen-free-space view (the closed
  // loop's constraints do; a dataset, which does not record it, saves about 5 ms a frame).
  bool seen_free_view = true;
  // Not a file setting: with ground_truth, whether the frame is also checked against MuJoCo (the
  // self-filter not applied counted, per-object IoU) and its hole regions counted (holes.holes).
  // A dataset records the true labels and the per-frame registration, not the checks.
  bool truth_checks = true;

  template <class V>
  void visit(V& v) {
    v("kinect", kinect, "camera and noise model");
    v("hole_fill", hole_fill, "filling of small depth holes before the cloud is built");
    v("ground_truth", ground_truth, "check every frame against MuJoCo and re-register the camera");
    v("workspace_min_base_m", workspace_min_base_m, "pass-through box minimum, base frame (m)");
    v("workspace_max_base_m", workspace_max_base_m, "pass-through box maximum, base frame (m)");
    v("median_bin_m", median_bin_m, "depth bin of the 5x5x5 median filter (m)", config::Range{1e-4, 1.0});
    v("median_min_support", median_min_support, "neighbours needed to keep a point", config::Range{1, 25});
    v("threads", threads, "threads of the noise model and the median (1 or 2; same result)", config::Range{1, 2});
    v("self_filter", self_filter, "self-filter applied to the cloud", config::Choices{{"model", "ids", "none"}});
    v("self_filter_margin_m", self_filter_margin_m, "padding of the arm's link geometry (m)", config::Range{0.0, 0.5});
    v("touch_sigma_m", touch_sigma_m, "marker touch measurement error per axis (m)", config::Range{0.0, 0.1});
    v("touch_yaw_sigma_deg", touch_yaw_sigma_deg, "marker touch yaw error (deg)", config::Range{0.0, 10.0});
    v("refine_marker_with_depth", refine_marker_with_depth, "refine the marker pose with the depth plane");
    v("marker_side_m", marker_side_m, "marker side incl. border (m)", config::Range{0.001, 2.0});
    v("marker_id", marker_id, "ArUco id (DICT_4X4_50)", config::Range{0, 49});
    v("segmentation", segmentation, "hue segmentation");
  }
};

PipelineSettings load_pipeline_settings(const std::string& yaml_path);

struct ObjectTruth {
  std::string name;      // MuJoCo body name
  bool is_target = false;
  int cluster = -1;      // index of the best-matching cluster, -1 none
  double iou = 0;        // pixels of the filtered cloud: true body vs that cluster
  std::size_t true_pixels = 0;
  Vec3 true_pos_base_m = Vec3::Zero();
};

struct StageTimes {  // wall seconds
  double render = 0, segmentation_render = 0, noise = 0, hole_fill = 0, registration = 0, cloud = 0, filters = 0,
         segmentation = 0, transform = 0, self_filter = 0;
};

struct FrameResult {
  RenderedFrame clean;               // RGB and clean depth
  cloud::DepthImage depth;           // noisy depth (clean with noise off), as the sensor gives it
  cloud::DepthImage filled_depth;    // `depth` with its small holes filled: the cloud is built from it
  std::vector<std::uint8_t> hole_filled;  // per pixel, 1 where filled_depth was filled
  std::vector<float> seen_z;         // per pixel, depth up to which its ray is seen free (cloud::fill_holes; seen_free_view only)
  cloud::HoleFillCounts holes;       // holes of `depth`, and how many of their pixels were filled
  cloud::LabelImage body_id;         // true body per pixel of `filled_depth` (-1 none)
  cloud::LabelImage labels;          // segmentation label per pixel of the filtered cloud
  cloud::Intrinsics K;
  NoiseCounts noise;
  bool marker_found = false;
  Iso3 T_base_cam_est = Iso3::Identity();   // by eq. (1)
  Iso3 T_base_cam_true = Iso3::Identity();  // MuJoCo's camera (optical frame)
  cloud::PoseError registration_error;
  cloud::PointCloud cloud;                 // filtered, registered, labelled, base frame
  cloud::DepthView view;                   // what the frame proves free, registered like the cloud
  std::vector<std::uint32_t> cloud_pixel;  // the pixel of each point of `cloud`
  std::vector<cloud::Cluster> clusters;    // centroids in the base frame (eq. 14 for targets)
  std::vector<ObjectTruth> objects;
  std::size_t points_valid = 0, removed_pass_through = 0, removed_median = 0;
  std::size_t robot_points_true = 0;       // points of the arm (by true id) before self-filtering
  std::size_t removed_self_ids = 0, removed_self_model = 0;
  std::size_t robot_points_left = 0;       // true arm points left after the applied self-filter
  std::string warning;
  StageTimes times;
  // Injected faults (depth_faults.hpp): pixels the fault changed, readings rejected as not
  // finite or out of the sensor's range, and whether the marker was hidden (registration held).
  std::size_t pixels_corrupted = 0, readings_rejected = 0;
  bool marker_hidden = false;
};

// Renders and processes frames of one world; owns the renderer (and its GL context).
class FramePipeline {
 public:
  FramePipeline(const sim::World& world, const PipelineSettings& s);
  const cloud::Intrinsics& intrinsics() const { return renderer_.intrinsics(); }
  const PipelineSettings& settings() const { return s_; }

  // Processes the world's current state (kinematics must be up to date). `rng` drives the
  // noise and, on the first frame, the touch measurement error (the marker is measured once).
  // `faults` (optional) corrupts the frame's depth and hides the marker (depth_faults.hpp).
  void process(sim::World& world, Rng& rng, FrameResult& out, const FrameFaults* faults = nullptr);
  // Takes over another pipeline's marker touch measurement and camera registration (a second
  // pipeline of the same camera, e.g. another frame in flight, must not measure them again).
  void adopt_registration(const FramePipeline& other) {
    T_base_marker_measured_ = other.T_base_marker_measured_;
    registration_ = other.registration_;
  }

 private:
  PipelineSettings s_;
  cloud::HueSegmentationSettings seg_;
  OffscreenRenderer renderer_;
  std::vector<std::string> objects_;  // bodies checked for IoU: obstacle_*, target_*
  std::optional<Iso3> T_base_marker_measured_;  // the touch measurement, taken once
  struct Registration {
    bool marker_found;
    Iso3 T_base_cam;
  };
  std::optional<Registration> registration_;  // the last one (reused without ground_truth)
};

}  // namespace pcavr::sensor
