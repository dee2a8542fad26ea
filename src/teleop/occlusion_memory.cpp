#include "teleop/occlusion_memory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cloud/self_filter.hpp"

namespace pcavr::teleop {

namespace {

constexpr std::int32_t kNoTarget = std::numeric_limits<std::int32_t>::min();
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

std::int32_t target_label(const std::vector<cloud::Cluster>& clusters) {
  for (const auto& cl : clusters)
    if (cl.is_target) return cl.label;
  return kNoTarget;
}

// A target cluster for a frame that has none (the arm hides all of the target): a label above
// every other, its centroid from the restored points.
std::int32_t add_target_cluster(std::vector<cloud::Cluster>& clusters) {
  std::int32_t top = 0;
  for (const auto& cl : clusters) top = std::max(top, cl.label);
  cloud::Cluster cl;
  cl.label = top + 1;
  cl.is_target = true;
  clusters.push_back(cl);
  return cl.label;
}

void push_point(cloud::PointCloud& c, const Eigen::Vector3f& p_m, std::int32_t label) {
  c.p_m.push_back(p_m);
  if (c.has_rgb()) c.rgb.push_back(0);
  if (c.has_labels()) c.label.push_back(label);
}

}  // namespace

void OcclusionMemory::FramePoints::take(const cloud::PointCloud& c, const std::vector<std::uint32_t>& pixel, std::size_t n_pixels) {
  if (p_m.size() != n_pixels) {
    p_m.assign(n_pixels, Eigen::Vector3f::Constant(NAN));
    label.assign(n_pixels, cloud::kLabelNone);
    point_of.assign(n_pixels, kNone);
  }
  keep.assign(c.size(), true);
  any_removed = false;
  set = std::min(pixel.size(), c.size());
  for (std::size_t k = 0; k < set; ++k) {
    p_m[pixel[k]] = c.p_m[k];
    point_of[pixel[k]] = k;
    if (c.has_labels()) label[pixel[k]] = c.label[k];
  }
}

void OcclusionMemory::FramePoints::release(const std::vector<std::uint32_t>& pixel) {
  for (std::size_t k = 0; k < set; ++k) {
    p_m[pixel[k]] = Eigen::Vector3f::Constant(NAN);
    point_of[pixel[k]] = kNone;
    label[pixel[k]] = cloud::kLabelNone;
  }
  set = 0;
}

// Within the arm's outline the frame's reading is the arm's edge's (the median's mix, an edge
// fill's far side): what the camera saw here without the arm beside it bounds the ray when
// nearer, and its point replaces the frame's. Not remembered itself.
void OcclusionMemory::bound_near_arm(std::size_t i, SceneCloud& f, FramePoints& fp) {
  cloud::DepthView& v = f.view;
  if (range_m_[i] >= v.range_m[i]) return;
  v.range_m[i] = range_m_[i];
  const bool has_point = p_m_[i].allFinite();
  if (v.in_cloud.size() == v.range_m.size()) v.in_cloud[i] = has_point;
  if (has_point && fp.point_of[i] != kNone) {
    f.cloud.p_m[fp.point_of[i]] = p_m_[i];
  } else if (has_point) {
    push_point(f.cloud, p_m_[i], cloud::kLabelNone);
    ++restored_;
  } else if (fp.point_of[i] != kNone) {
    fp.keep[fp.point_of[i]] = false;  // its start is no point now; the frame's farther point would be one in unseen space
    fp.any_removed = true;
  }
}

// A pixel the arm hides now: what the camera last saw there, the target's under the frame's
// target label (a cluster made for it when the frame has none).
void OcclusionMemory::restore_hidden(std::size_t i, SceneCloud& f, std::int32_t& target, TargetSum& sum) {
  cloud::DepthView& v = f.view;
  if (range_m_[i] == cloud::DepthView::kUnconstrained) return;  // never seen without the arm
  if (target_[i] && target == kNoTarget) target = add_target_cluster(f.clusters);
  const std::int32_t label = target_[i] ? target : cloud::kLabelNone;
  v.range_m[i] = range_m_[i];
  v.label[i] = label;
  if (!p_m_[i].allFinite()) return;
  if (v.in_cloud.size() == v.range_m.size()) v.in_cloud[i] = 1;
  push_point(f.cloud, p_m_[i], label);
  if (target_[i]) {
    sum.p_m += p_m_[i].cast<double>();
    ++sum.n;
  }
  ++restored_;
}

void OcclusionMemory::apply(SceneCloud& f, const std::vector<std::uint32_t>& pixel) {
  cloud::DepthView& v = f.view;
  restored_ = 0;
  if (v.empty()) return;
  const std::size_t N = v.range_m.size();
  if (range_m_.size() != N) {
    range_m_.assign(N, cloud::DepthView::kUnconstrained);
    p_m_.assign(N, Eigen::Vector3f::Constant(NAN));
    target_.assign(N, 0);
  }
  std::int32_t target = target_label(f.clusters);
  const bool had_target = target != kNoTarget;
  FramePoints& fp = fp_;
  fp.take(f.cloud, pixel, N);
  TargetSum sum;  // of the restored target points, for a cluster made here
  for (std::size_t i = 0; i < N; ++i) {
    // Not the target's pixels: the target may move (a press task's plate, which the tool presses
    // down) and its points are not forbidden where it is unforbidden.
    const bool is_target = target != kNoTarget && fp.label[i] == target;
    const bool near_arm = v.near_arm.size() == N && v.near_arm[i] && !target_[i] && !is_target;
    if (near_arm && range_m_[i] != cloud::DepthView::kUnconstrained) {
      bound_near_arm(i, f, fp);
    } else if (v.range_m[i] != cloud::DepthView::kUnconstrained) {
      range_m_[i] = v.range_m[i];
      p_m_[i] = fp.p_m[i];
      // A target pixel seen without a class since stays the target's: the arm's outline passing
      // over it is filled from the far side (the target's depth) with the arm's grey colour.
      target_[i] = is_target || (target_[i] && fp.label[i] == cloud::kLabelNone);
    } else {
      restore_hidden(i, f, target, sum);
    }
  }
  if (fp.any_removed) {
    fp.keep.resize(f.cloud.size(), true);
    cloud::keep_points(f.cloud, fp.keep);
  }
  fp.release(pixel);
  if (!had_target && sum.n > 0) {
    cloud::Cluster& cl = f.clusters.back();
    cl.centroid_m = sum.p_m / static_cast<double>(sum.n);
    cl.points = sum.n;
  }
}

}  // namespace pcavr::teleop
