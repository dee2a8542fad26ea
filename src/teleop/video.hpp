#pragma once
// `pcavr run --video FILE.mp4`: the run rendered headless from the scene's camera at 30 frames
// per simulated second, with the constraint cloud, the proxy (blue), the HIP (orange) and the
// device force (red arrow, 3 cm per newton) drawn over it. Written to a temporary name and
// renamed when complete.
#include <memory>
#include <string>

#include "cloud/point_cloud.hpp"
#include "sim/world.hpp"

namespace pcavr::teleop {

class RunVideo {
 public:
  RunVideo(const sim::World& world, const std::string& path, double fps = 30.0, const std::string& camera = "kinect");
  ~RunVideo();
  RunVideo(const RunVideo&) = delete;
  RunVideo& operator=(const RunVideo&) = delete;

  double fps() const { return fps_; }
  // Renders the world's current state (kinematics up to date) with the overlays.
  void frame(sim::World& world, const cloud::PointCloud& cloud, const Vec3& hip_m, const Vec3& proxy_m,
             const Vec3& f_device_N, double t_s);
  // Closes the file and moves it into place. Without finish() the partial file is removed.
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double fps_;
};

}  // namespace pcavr::teleop
