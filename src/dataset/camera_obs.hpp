#pragma once
// Camera-rate observations of an episode: the synthetic Kinect (sensor::FramePipeline: render,
// noise, hole filling, marker registration by paper 000 eq. (1), filters, hue segmentation) run
// on a copy of the world at each frame time, so the episode's physics is untouched. Per frame:
// RGB, the depth the cloud is built from (uint16 mm, 0 = no reading), the true body per pixel,
// the true and the marker-estimated camera pose, and optionally the filtered, registered,
// labelled base-frame cloud with each point's pixel.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/default_init_allocator.hpp"
#include "core/math.hpp"
#include "core/rng.hpp"
#include "sim/world.hpp"

namespace pcavr::sensor {
class FramePipeline;
struct FrameResult;
}

namespace pcavr::dataset {

// The frame arrays grow by resize() and are then written in full (UninitVector: not zeroed first).
struct CameraData {
  int width = 0, height = 0;
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
  std::size_t frames = 0;
  std::vector<double> time_s;
  std::vector<long long> tick;             // physics tick of the frame (its state is the row state of that tick)
  UninitVector<std::uint8_t> rgb;           // frames x H x W x 3
  UninitVector<std::uint16_t> depth_mm;     // frames x H x W: the sensor's depth (small holes filled)
  UninitVector<std::uint16_t> cloud_depth_mm;  // frames x H x W: the cloud's (5x5x5-median-filtered) depth at its pixels, else 0
  bool true_labels = true;
  UninitVector<std::int16_t> labels;        // frames x H x W: MuJoCo body id, -1 none (true_labels only)
  std::vector<double> T_base_cam_true;     // frames x 4 x 4 (optical frame: x right, y down, z forward)
  std::vector<double> T_base_cam_est;      // frames x 4 x 4, by the marker (eq. 1)
  std::vector<std::int8_t> marker_found;
  bool cloud = false;
  UninitVector<float> cloud_points_m;       // all frames' points x 3 (base frame)
  UninitVector<std::int32_t> cloud_labels;  // segmentation label per point
  UninitVector<std::uint32_t> cloud_pixel;  // v * W + u of each point
  std::vector<long long> cloud_offsets;    // frames + 1: frame f's points are [off[f], off[f+1])
  std::string body_names_json;             // ["world", "table", ...] indexed by body id
};

// Metric depth in whole millimetres, as the episode stores it: lround(z * 1000) capped at 65535,
// 0 where there is no reading (z <= 0, NaN, infinite). Four pixels at a time in SSE2 lanes with
// the same double arithmetic (the compiler kept the plain loop scalar: 2.4 % of a camera frame).
void depth_to_mm(const float* z_m, std::size_t n, std::uint16_t* mm);

// A worker process writes episode after episode: each episode's frame arrays (hundreds of MB,
// so mmap'ed by malloc) are handed back once written and the next episode's recorder takes them
// over, capacity kept. Freed and allocated anew, every page of them was faulted in again: a
// quarter of a camera frame's time on this machine.
void recycle_camera_data(CameraData&& d);

class CameraRecorder {
 public:
  // `settings_yaml`: the pipeline settings (config/sensor/kinect_v1.yaml or the episode's scaled copy).
  // `true_labels`: the pipeline's ground truth on (true body per pixel, the camera re-registered
  // from the marker every frame); off, the camera is registered on the first frame, as in the loop.
  // `duration_s`: the episode's limit; the frames' arrays are sized for it once (growing them frame
  // by frame copied and page-faulted each frame's megabytes again).
  CameraRecorder(const sim::World& world, const std::string& settings_yaml, double rate_hz, bool cloud, bool true_labels,
                 std::uint64_t seed, double duration_s);
  ~CameraRecorder();
  // Before step() of tick `tick`: captures a frame of the world's current state when one is due.
  void before_tick(const sim::World& world, long tick, double dt_s);
  CameraData& data() { return d_; }

 private:
  std::unique_ptr<sim::World> snapshot_;
  std::unique_ptr<sensor::FramePipeline> pipeline_;
  double rate_hz_;
  Rng rng_;
  std::unique_ptr<sensor::FrameResult> frame_;  // reused: its buffers are allocated once
  CameraData d_;
};

}  // namespace pcavr::dataset
