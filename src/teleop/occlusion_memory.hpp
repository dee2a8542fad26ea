#pragma once
// What the arm hides, the camera saw before. A live frame has no reading behind the arm (its
// pixels are self-filtered and impose nothing), so an obstacle the arm passes in front of would
// vanish from the cloud just when the tool is near it. The camera and the world are static
// except for the arm: a pixel the arm covers now keeps what the camera last saw there (its
// point, labelled kLabelNone: forbidden, no guidance cluster, since cluster labels change from
// frame to frame; and its range for the seen free space). A point of the target cluster keeps
// being the target's, under the frame's target label, so that it is forbidden exactly when the
// target is: a press task's plate, which the tool covers as it presses, stays unforbidden (a
// frame without a target cluster gets one for them). A target pixel later read without a class
// stays the target's too: that is the arm's outline passing over it (the hole filling gives its
// dropout the far side's depth, the target's, under the arm's grey colour), which would
// otherwise leave a trail of forbidden points on an unforbidden plate. A pixel within the arm's
// outline (`DepthView::near_arm`: the median mixes the arm's depths into it, an edge fill keeps
// its far side) takes the range and point remembered from a frame without the arm beside it,
// when that range is nearer, and is not remembered itself: the arm's edge would otherwise prove
// the flank of an obstacle beside the tool free (paper000_T3_env2, live, the green cylinder).
// Applied in delivery
// order, so the result does not depend on the camera workers' timing.
#include <cstdint>
#include <vector>

#include "teleop/scene_cloud.hpp"

namespace pcavr::teleop {

class OcclusionMemory {
 public:
  // `pixel[k]`: the pixel of cloud point k. Fills the arm's pixels of `frame` from memory, then
  // remembers the frame's own readings.
  void apply(SceneCloud& frame, const std::vector<std::uint32_t>& pixel);
  std::size_t restored_points() const { return restored_; }  // points added to the last frame

 private:
  // The frame's own points by pixel, before anything is added. Kept across frames: set at the
  // frame's pixels and put back to "none" there afterwards (filling the image's 7 MB of it anew
  // every frame cost more than the frame's points).
  struct FramePoints {
    std::vector<Eigen::Vector3f> p_m;   // per pixel: the frame's point (NaN: none)
    std::vector<std::int32_t> label;    // per pixel: its label (kLabelNone: none)
    std::vector<std::size_t> point_of;  // per pixel: its index in the cloud (none: SIZE_MAX)
    std::vector<bool> keep;             // per point: false to be taken out (points added later are kept)
    bool any_removed = false;
    std::size_t set = 0;                // pixel[0 .. set) are set
    void take(const cloud::PointCloud& c, const std::vector<std::uint32_t>& pixel, std::size_t n_pixels);
    void release(const std::vector<std::uint32_t>& pixel);
  };
  struct TargetSum {
    Vec3 p_m = Vec3::Zero();  // base frame, m
    std::size_t n = 0;
  };
  void bound_near_arm(std::size_t pixel, SceneCloud& frame, FramePoints& fp);
  void restore_hidden(std::size_t pixel, SceneCloud& frame, std::int32_t& target, TargetSum& sum);

  std::vector<Eigen::Vector3f> p_m_;  // per pixel: the last point seen there (NaN: none)
  std::vector<float> range_m_;        // per pixel: the last range seen there (+inf: never seen)
  std::vector<std::uint8_t> target_;  // per pixel: the last point seen there was the target's
  std::size_t restored_ = 0;
  FramePoints fp_;
};

}  // namespace pcavr::teleop
