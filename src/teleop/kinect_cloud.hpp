#pragma once
// The synthetic Kinect as the loop's cloud source: each capture runs the papers' pipeline
// (sensor::FramePipeline: render, noise, marker registration by eq. 1, pass-through, 5x5x5
// median, hue segmentation, self-filter) and hands the constraint engine the labelled base-frame
// cloud. Of the target-coloured clusters, the one nearest the task's goal is the target (the
// operator designates it); the others are obstacles like any object.
#include <memory>

#include "core/rng.hpp"
#include "teleop/scene_cloud.hpp"

namespace pcavr::sensor {
class FramePipeline;
}

namespace pcavr::teleop {

class KinectCloud {
 public:
  KinectCloud(const sim::World& world, const std::string& settings_yaml, std::uint64_t seed);
  ~KinectCloud();
  // Processes the world's current state (kinematics up to date) into `out`. Returns the
  // frame's warning ("" when none).
  std::string capture(sim::World& world, const Vec3& goal_base_m, SceneCloud& out);
  double last_frame_wall_s() const { return last_wall_s_; }

 private:
  std::unique_ptr<sensor::FramePipeline> pipeline_;
  Rng rng_;
  double last_wall_s_ = 0;
};

}  // namespace pcavr::teleop
