#include "teleop/kinect_cloud.hpp"

#include <chrono>
#include <limits>

#include "sensor/frame_pipeline.hpp"

namespace pcavr::teleop {

namespace {

sensor::PipelineSettings loop_settings(const std::string& yaml) {
  sensor::PipelineSettings s = sensor::load_pipeline_settings(yaml);
  s.ground_truth = false;
  return s;
}

}  // namespace

KinectCloud::KinectCloud(const sim::World& world, const std::string& settings_yaml, std::uint64_t seed, bool concurrent)
    : snapshot_(std::make_unique<sim::World>(world.clone())),
      pipeline_(std::make_unique<sensor::FramePipeline>(*snapshot_, loop_settings(settings_yaml))),
      rng_(make_rng(seed, 0x4b1ec7ull)),
      concurrent_(concurrent) {}

KinectCloud::~KinectCloud() {
  if (pending_.valid()) pending_.wait();
}

void KinectCloud::begin(const sim::World& world, const Vec3& goal) {
  if (pending_.valid()) pending_.wait();
  snapshot_->set_state(world.state());  // the same state, kinematics recomputed in the copy
  if (concurrent_) {
    pending_ = std::async(std::launch::async, [this, goal] { return process(goal); });
  } else {
    std::promise<Frame> done;
    done.set_value(process(goal));
    pending_ = done.get_future();
  }
}

std::string KinectCloud::collect(SceneCloud& out) {
  Frame f = pending_.get();  // rethrows what the frame threw
  out = std::move(f.cloud);
  return f.warning;
}

std::string KinectCloud::capture(sim::World& world, const Vec3& goal, SceneCloud& out) {
  begin(world, goal);
  return collect(out);
}

KinectCloud::Frame KinectCloud::process(const Vec3& goal) {
  const auto t0 = std::chrono::steady_clock::now();
  sensor::FrameResult frame;
  pipeline_->process(*snapshot_, rng_, frame);
  Frame f;
  f.warning = frame.warning;
  SceneCloud& out = f.cloud;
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
  return f;
}

}  // namespace pcavr::teleop
