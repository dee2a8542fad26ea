#pragma once
// Settings of the synthetic Kinect v1 (config/sensor/kinect_v1.yaml). Defaults are the Kinect v1
// figures in docs/sensor.md, "What each stage does" (Nguyen, Izadi & Lovell 2012 for the axial noise).
#include <cstdint>
#include <string>

#include "core/config.hpp"

namespace pcavr::sensor {

struct KinectNoiseSettings {
  bool enabled = true;                 // false: the output depth is the clean rendered depth
  double min_range_m = 0.5;            // closer -> 0 (no reading)
  double max_range_m = 4.0;            // farther -> 0
  // Disparity quantisation: z = b f / d, d in steps of 1/subpixel px.
  bool quantise = true;
  double baseline_m = 0.075;
  double focal_px = 580.0;
  double subpixel = 8.0;
  // Axial noise sigma_z(z) = a + b (z - z0)^2 (Nguyen, Izadi & Lovell 2012).
  double sigma_a_m = 0.0012;
  double sigma_b_per_m = 0.0019;
  double sigma_z0_m = 0.4;
  double lateral_sigma_px = 0.8;       // lateral noise: depth sampled at a jittered pixel
  // Dropouts: no reading where the depth jumps by more than edge_jump_m to a 4-neighbour, with
  // probability edge_dropout_prob; and where the surface is seen at more than grazing_deg from
  // its normal.
  double edge_jump_m = 0.05;
  double edge_dropout_prob = 0.7;
  double grazing_deg = 78.0;

  template <class V>
  void visit(V& v) {
    v("enabled", enabled, "apply the Kinect noise model (false: clean depth)");
    v("min_range_m", min_range_m, "nearest valid reading (m)", config::Range{0.0, 10.0});
    v("max_range_m", max_range_m, "farthest valid reading (m)", config::Range{0.0, 20.0});
    v("quantise", quantise, "quantise depth to 1/subpixel disparity steps");
    v("baseline_m", baseline_m, "projector-camera baseline (m)", config::Range{0.001, 1.0});
    v("focal_px", focal_px, "IR camera focal length (px)", config::Range{1.0, 10000.0});
    v("subpixel", subpixel, "disparity steps per pixel", config::Range{1.0, 1024.0});
    v("sigma_a_m", sigma_a_m, "axial noise constant term (m)", config::Range{0.0, 1.0});
    v("sigma_b_per_m", sigma_b_per_m, "axial noise quadratic term (1/m)", config::Range{0.0, 1.0});
    v("sigma_z0_m", sigma_z0_m, "axial noise reference depth (m)", config::Range{0.0, 10.0});
    v("lateral_sigma_px", lateral_sigma_px, "lateral noise (px)", config::Range{0.0, 10.0});
    v("edge_jump_m", edge_jump_m, "depth jump that counts as an edge (m)", config::Range{0.0, 10.0});
    v("edge_dropout_prob", edge_dropout_prob, "dropout probability at an edge", config::Range{0.0, 1.0});
    v("grazing_deg", grazing_deg, "incidence angle beyond which readings drop out (deg)", config::Range{0.0, 90.0});
  }
};

struct KinectSettings {
  std::string camera = "kinect";  // MuJoCo camera name
  int width = 640;
  int height = 480;
  double rate_hz = 30.0;
  KinectNoiseSettings noise;

  template <class V>
  void visit(V& v) {
    v("camera", camera, "MuJoCo camera name");
    v("width", width, "image width (px)", config::Range{16, 4096});
    v("height", height, "image height (px)", config::Range{16, 4096});
    v("rate_hz", rate_hz, "frame rate (Hz)", config::Range{0.1, 1000.0});
    v("noise", noise, "Kinect v1 depth noise model");
  }
};

// Loads settings from YAML (InputError naming file/line/key on bad input).
KinectSettings load_kinect_settings(const std::string& yaml_path);
// The same, from YAML text; `name` stands for the file in messages.
KinectSettings parse_kinect_settings(const std::string& text, const std::string& name);

}  // namespace pcavr::sensor
