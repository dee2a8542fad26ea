#include "teleop/kinect_cloud.hpp"

#include <chrono>
#include <limits>

#include "sensor/frame_pipeline.hpp"

namespace pcavr::teleop {

KinectCloud::KinectCloud(const sim::World& world, const std::string& settings_yaml, std::uint64_t seed)
    : pipeline_(std::make_unique<sensor::FramePipeline>(world, sensor::load_pipeline_settings(settings_yaml))),
      rng_(make_rng(seed, 0x4b1ec7ull)) {}

KinectCloud::~KinectCloud() = default;

std::string KinectCloud::capture(sim::World& world, const Vec3& goal, SceneCloud& out) {
  const auto t0 = std::chrono::steady_clock::now();
  sensor::FrameResult frame;
  pipeline_->process(world, rng_, frame);
  out.cloud = std::move(frame.cloud);
  out.clusters = std::move(frame.clusters);
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < out.clusters.size(); ++i) {
    if (!out.clusters[i].is_target) continue;
    const double d = (out.clusters[i].centroid_m - goal).norm();
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  for (std::size_t i = 0; i < out.clusters.size(); ++i) out.clusters[i].is_target = static_cast<int>(i) == best;
  last_wall_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return frame.warning;
}

}  // namespace pcavr::teleop
