#pragma once
// The synthetic Kinect as the loop's cloud source: each capture runs the papers' pipeline
// (sensor::FramePipeline: render, noise, marker registration by eq. 1, pass-through, 5x5x5
// median, hue segmentation, self-filter) and hands the constraint engine the labelled base-frame
// cloud. Of the target-coloured clusters, the one nearest the task's goal is the target (the
// operator designates it); the others are obstacles like any object.
//
// Live frames go through begin() / collect(): begin() snapshots the world's state into the
// camera's own copy of the world and processes it (on a second thread when concurrent, else at
// once); collect() hands the frame over. The loop delivers a frame one camera period after its
// capture, so the result does not depend on the thread's timing: concurrent and sequential runs
// give identical outputs.
#include <future>
#include <memory>

#include "core/rng.hpp"
#include "teleop/scene_cloud.hpp"

namespace pcavr::sensor {
class FramePipeline;
}

namespace pcavr::teleop {

class KinectCloud {
 public:
  // The pipeline runs without its per-frame ground-truth checks (the loop uses only the cloud).
  KinectCloud(const sim::World& world, const std::string& settings_yaml, std::uint64_t seed, bool concurrent = true);
  ~KinectCloud();  // waits for a frame in progress
  // Processes the world's current state (kinematics up to date) into `out`, now. Returns the
  // frame's warning ("" when none).
  std::string capture(sim::World& world, const Vec3& goal_base_m, SceneCloud& out);
  // Starts a frame of the world's current state (kinematics up to date); at most one at a time.
  void begin(const sim::World& world, const Vec3& goal_base_m);
  bool pending() const { return pending_.valid(); }
  // Waits for the frame begun last and moves it into `out`; returns its warning.
  std::string collect(SceneCloud& out);
  // Wall time of the last frame's processing (s).
  double last_frame_wall_s() const { return last_wall_s_; }

 private:
  struct Frame {
    SceneCloud cloud;
    std::string warning;
  };
  Frame process(const Vec3& goal_base_m);

  std::unique_ptr<sim::World> snapshot_;  // the camera's copy of the world
  std::unique_ptr<sensor::FramePipeline> pipeline_;
  Rng rng_;
  bool concurrent_;
  std::future<Frame> pending_;
  double last_wall_s_ = 0;
};

}  // namespace pcavr::teleop
