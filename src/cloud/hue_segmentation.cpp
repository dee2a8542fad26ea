#include "cloud/hue_segmentation.hpp"

#include <algorithm>
#include <cmath>

namespace pcavr::cloud {

void rgb_to_hsv(std::uint32_t rgb, double& hue_deg, double& sat, double& val) {
  const double r = ((rgb >> 16) & 0xFF) / 255.0, g = ((rgb >> 8) & 0xFF) / 255.0, b = (rgb & 0xFF) / 255.0;
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), c = mx - mn;
  val = mx;
  sat = mx > 0 ? c / mx : 0.0;
  if (c <= 0) {
    hue_deg = 0;
    return;
  }
  double h;
  if (mx == r)
    h = std::fmod((g - b) / c, 6.0);
  else if (mx == g)
    h = (b - r) / c + 2.0;
  else
    h = (r - g) / c + 4.0;
  h *= 60.0;
  if (h < 0) h += 360.0;
  hue_deg = h;
}

Segmentation segment_by_hue(const OrganizedCloud& cloud, const HueSegmentationSettings& s) {
  const int W = cloud.width, H = cloud.height;
  const std::size_t N = static_cast<std::size_t>(W) * H;
  Segmentation out;
  out.label.assign(N, kLabelNone);
  if (cloud.rgb.size() != N) return out;
  // Per-pixel class (-1: none).
  std::vector<int> cls(N, -1);
  const auto class_of = [&s](std::uint32_t rgb) {
    double h, sat, val;
    rgb_to_hsv(rgb, h, sat, val);
    if (sat < s.min_saturation || val < s.min_value) return -1;
    for (std::size_t k = 0; k < s.classes.size(); ++k) {
      double d = std::abs(h - s.classes[k].hue_deg);
      d = std::min(d, 360.0 - d);
      if (d <= s.classes[k].tolerance_deg) return static_cast<int>(k);
    }
    return -1;
  };
  // A rendered frame's neighbouring pixels mostly share their colour (nine in ten on the work
  // cell's frames): the last colour's class is kept.
  std::uint32_t last_rgb = 0xFFFFFFFFu;  // no 24-bit colour
  int last_cls = -1;
  for (std::size_t i = 0; i < N; ++i) {
    if (!cloud.is_valid(i)) continue;
    if (cloud.rgb[i] != last_rgb) {
      last_rgb = cloud.rgb[i];
      last_cls = class_of(last_rgb);
    }
    cls[i] = last_cls;
  }
  // Connected components (8-neighbourhood, same class, 3-D gap below connect_m).
  const float gap2 = static_cast<float>(s.connect_m * s.connect_m);
  std::vector<std::int32_t> comp(N, -1);
  std::vector<std::size_t> stack, members;
  std::vector<int> per_class_count(s.classes.size(), 0);
  for (std::size_t seed = 0; seed < N; ++seed) {
    if (cls[seed] < 0 || comp[seed] >= 0) continue;
    const std::int32_t id = static_cast<std::int32_t>(out.clusters.size()) + 1;
    members.clear();
    stack.assign(1, seed);
    comp[seed] = id;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      members.push_back(i);
      const int u = static_cast<int>(i % W), v = static_cast<int>(i / W);
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du, vv = v + dv;
          if ((du == 0 && dv == 0) || uu < 0 || vv < 0 || uu >= W || vv >= H) continue;
          const std::size_t j = static_cast<std::size_t>(vv) * W + uu;
          if (comp[j] >= 0 || cls[j] != cls[seed]) continue;
          if ((cloud.p_cam_m[j] - cloud.p_cam_m[i]).squaredNorm() > gap2) continue;
          comp[j] = id;
          stack.push_back(j);
        }
    }
    if (static_cast<int>(members.size()) < s.min_points) {
      for (std::size_t i : members) comp[i] = 0;  // visited, no cluster
      continue;
    }
    Cluster c;
    c.label = id;
    c.is_target = s.classes[cls[seed]].is_target;
    c.name = s.classes[cls[seed]].name + "_" + std::to_string(per_class_count[cls[seed]]++);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i : members) {
      out.label[i] = id;
      sum += cloud.p_cam_m[i].cast<double>();
    }
    c.points = members.size();
    c.centroid_m = sum / static_cast<double>(members.size());
    out.clusters.push_back(c);
    out.cluster_class.push_back(cls[seed]);
  }
  return out;
}

void update_centroids(const PointCloud& labelled, std::vector<Cluster>& clusters) {
  std::vector<Eigen::Vector3d> sum(clusters.size(), Eigen::Vector3d::Zero());
  std::vector<std::size_t> n(clusters.size(), 0);
  for (std::size_t i = 0; i < labelled.size() && i < labelled.label.size(); ++i) {
    const std::int32_t l = labelled.label[i];
    if (l < 1 || static_cast<std::size_t>(l) > clusters.size()) continue;
    sum[l - 1] += labelled.p_m[i].cast<double>();
    ++n[l - 1];
  }
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    clusters[k].points = n[k];
    // paper 000 eq. (14): P_pole = mean of the target cluster's points.
    clusters[k].centroid_m = n[k] ? Eigen::Vector3d(sum[k] / static_cast<double>(n[k])) : Eigen::Vector3d::Zero();
  }
}

}  // namespace pcavr::cloud
