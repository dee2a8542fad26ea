#include "teleop/kinect_cloud.hpp"

#include <limits>

#include "core/error.hpp"
#include "sensor/frame_pipeline.hpp"

namespace pcavr::teleop {

KinectCloud::KinectCloud(const sim::World& world, const std::string& settings_yaml, std::uint64_t seed, int workers,
                         bool concurrent)
    : rng_(make_rng(seed, 0x4b1ec7ull)), concurrent_(concurrent) {
  sensor::PipelineSettings s = sensor::load_pipeline_settings(settings_yaml);
  s.ground_truth = false;
  for (int i = 0; i < std::max(1, workers); ++i) {
    Worker w;
    w.snapshot = std::make_unique<sim::World>(world.clone());
    w.pipeline = std::make_unique<sensor::FramePipeline>(*w.snapshot, s);
    w.result = std::make_unique<sensor::FrameResult>();
    if (concurrent_) w.thread = std::make_unique<WorkerThread>();
    workers_.push_back(std::move(w));
  }
}

KinectCloud::~KinectCloud() {
  for (auto& f : in_flight_)
    if (f.valid()) f.wait();
}

void KinectCloud::begin(const sim::World& world, const Vec3& goal, const sensor::FrameFaults* faults) {
  if (in_flight_.size() >= workers_.size()) throw RuntimeError("camera: every worker has a frame in flight");
  Worker& w = workers_[next_];
  next_ = (next_ + 1) % workers_.size();
  w.snapshot->set_state(world.state());  // the same state, kinematics recomputed in the copy
  const std::uint64_t frame_seed = rng_();
  const sensor::FrameFaults ff = faults ? *faults : sensor::FrameFaults{};
  if (concurrent_) {
    in_flight_.push_back(w.thread->submit([this, &w, frame_seed, goal, ff] { return process(w, frame_seed, goal, ff); }));
  } else {
    std::promise<Frame> done;
    done.set_value(process(w, frame_seed, goal, ff));
    in_flight_.push_back(done.get_future());
  }
}

std::string KinectCloud::collect(SceneCloud& out, FrameStats* stats) {
  Frame f = in_flight_.front().get();  // rethrows what the frame threw
  in_flight_.pop_front();
  memory_.apply(f.cloud, f.pixel);
  out = std::move(f.cloud);
  if (stats) *stats = f.stats;
  return f.warning;
}

bool KinectCloud::collect_valid(SceneCloud& out, FrameStats* stats) {
  Frame f = in_flight_.front().get();
  in_flight_.pop_front();
  if (stats) *stats = f.stats;
  if (f.stats.points_valid == 0) return false;
  memory_.apply(f.cloud, f.pixel);
  out = std::move(f.cloud);
  return true;
}

void KinectCloud::discard(FrameStats* stats) {
  Frame f = in_flight_.front().get();
  in_flight_.pop_front();
  if (stats) *stats = f.stats;
}

std::string KinectCloud::capture(sim::World& world, const Vec3& goal, SceneCloud& out) {
  begin(world, goal);
  const std::string warning = collect(out);
  if (!registered_) {
    // One touch measurement and one registration for the camera, shared by every worker.
    for (std::size_t i = 1; i < workers_.size(); ++i) workers_[i].pipeline->adopt_registration(*workers_[0].pipeline);
    registered_ = true;
  }
  return warning;
}

KinectCloud::Frame KinectCloud::process(Worker& w, std::uint64_t frame_seed, const Vec3& goal,
                                        const sensor::FrameFaults& faults) {
  sensor::FrameResult& frame = *w.result;
  Rng rng = make_rng(frame_seed);
  const bool any = faults.depth != sensor::FrameFaults::Depth::kNone || faults.marker_hidden;
  w.pipeline->process(*w.snapshot, rng, frame, any ? &faults : nullptr);
  Frame f;
  f.warning = frame.warning;
  f.stats = FrameStats{frame.points_valid, frame.pixels_corrupted, frame.readings_rejected, frame.marker_hidden};
  SceneCloud& out = f.cloud;
  out.cloud = std::move(frame.cloud);
  out.clusters = std::move(frame.clusters);
  out.view = std::move(frame.view);
  f.pixel = std::move(frame.cloud_pixel);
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
  return f;
}

}  // namespace pcavr::teleop
