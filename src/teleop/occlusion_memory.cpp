#include "teleop/occlusion_memory.hpp"

#include <cmath>
#include <limits>

namespace pcavr::teleop {

void OcclusionMemory::apply(SceneCloud& f, const std::vector<std::uint32_t>& pixel) {
  cloud::DepthView& v = f.view;
  restored_ = 0;
  if (v.empty()) return;
  const std::size_t N = v.range_m.size();
  if (range_m_.size() != N) {
    range_m_.assign(N, cloud::DepthView::kUnconstrained);
    p_m_.assign(N, Eigen::Vector3f::Constant(NAN));
  }
  // The frame's own points by pixel, before anything is added.
  std::vector<Eigen::Vector3f> seen(N, Eigen::Vector3f::Constant(NAN));
  for (std::size_t k = 0; k < pixel.size() && k < f.cloud.size(); ++k) seen[pixel[k]] = f.cloud.p_m[k];
  cloud::PointCloud& c = f.cloud;
  for (std::size_t i = 0; i < N; ++i) {
    if (v.range_m[i] != cloud::DepthView::kUnconstrained) {
      range_m_[i] = v.range_m[i];
      p_m_[i] = seen[i];
      continue;
    }
    if (range_m_[i] == cloud::DepthView::kUnconstrained) continue;  // never seen without the arm
    v.range_m[i] = range_m_[i];
    v.label[i] = cloud::kLabelNone;
    if (!p_m_[i].allFinite()) continue;
    if (v.in_cloud.size() == N) v.in_cloud[i] = 1;
    c.p_m.push_back(p_m_[i]);
    if (c.has_rgb()) c.rgb.push_back(0);
    if (c.has_labels()) c.label.push_back(cloud::kLabelNone);
    ++restored_;
  }
}

}  // namespace pcavr::teleop
