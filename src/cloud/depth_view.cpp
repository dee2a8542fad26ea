#include "cloud/depth_view.hpp"

#include <cmath>

#include "cloud/hole_fill.hpp"

namespace pcavr::cloud {
namespace {

// Least squares of pixel = f * ratio + c over the valid pixels; false when fewer than 100 or the
// fit is no pinhole (RMS residual above max_rms_px).
bool fit_axis(const std::vector<double>& ratio, const std::vector<double>& pixel, double max_rms_px, double* f, double* c) {
  const double n = static_cast<double>(ratio.size());
  if (ratio.size() < 100) return false;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < ratio.size(); ++i) {
    sx += ratio[i];
    sy += pixel[i];
    sxx += ratio[i] * ratio[i];
    sxy += ratio[i] * pixel[i];
  }
  const double det = n * sxx - sx * sx;
  if (!(std::abs(det) > 1e-12)) return false;
  *f = (n * sxy - sx * sy) / det;
  *c = (sy - *f * sx) / n;
  double ss = 0;
  for (std::size_t i = 0; i < ratio.size(); ++i) ss += std::pow(pixel[i] - (*f * ratio[i] + *c), 2);
  return *f > 0 && std::sqrt(ss / n) <= max_rms_px;
}

}  // namespace

std::optional<DepthView> view_from_organized(int width, int height, const std::vector<Eigen::Vector3f>& p_m,
                                             const std::vector<std::int32_t>& labels, const Eigen::Isometry3d& T_cloud_sensor,
                                             std::string* why_not) {
  const auto fail = [&](const std::string& why) {
    if (why_not) *why_not = why;
    return std::optional<DepthView>{};
  };
  if (width < 2 || height < 2 || p_m.size() != static_cast<std::size_t>(width) * height) return fail("not an organised cloud");
  const Eigen::Isometry3d T_sensor_cloud = T_cloud_sensor.inverse();
  std::vector<double> xr, ur, yr, vr;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector3f& p = p_m[static_cast<std::size_t>(v) * width + u];
      if (!p.allFinite()) continue;
      const Eigen::Vector3d q = T_sensor_cloud * p.cast<double>();
      if (!(q.z() > 0)) return fail("a point lies behind the sensor of the VIEWPOINT header");
      xr.push_back(q.x() / q.z());
      ur.push_back(u);
      yr.push_back(q.y() / q.z());
      vr.push_back(v);
    }
  DepthView view;
  view.K.width = width;
  view.K.height = height;
  if (!fit_axis(xr, ur, 0.5, &view.K.fx_px, &view.K.cx_px) || !fit_axis(yr, vr, 0.5, &view.K.fy_px, &view.K.cy_px))
    return fail("the points are no pinhole projection of their grid seen from the VIEWPOINT (fit residual above 0.5 px)");
  view.T_cloud_cam = T_cloud_sensor;
  view.range_m.assign(p_m.size(), DepthView::kHole);
  view.label.assign(p_m.size(), kLabelNone);
  view.in_cloud.assign(p_m.size(), 0);
  for (std::size_t i = 0; i < p_m.size(); ++i) {
    view.in_cloud[i] = p_m[i].allFinite();
    if (p_m[i].allFinite()) view.range_m[i] = static_cast<float>((T_sensor_cloud * p_m[i].cast<double>()).norm());
    if (i < labels.size()) view.label[i] = labels[i];
  }
  return view;
}

std::size_t fill_view_holes(DepthView& view, PointCloud& cloud, const HoleFillSettings& s) {
  const int W = view.K.width, H = view.K.height;
  DepthImage z;
  z.width = W;
  z.height = H;
  z.z_m.assign(view.range_m.size(), 0.0f);
  const auto ray = [&](int u, int v) { return Eigen::Vector3d((u - view.K.cx_px) / view.K.fx_px, (v - view.K.cy_px) / view.K.fy_px, 1.0); };
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const float r = view.range_m[view.pixel(u, v)];
      if (r > 0 && std::isfinite(r)) z.z_m[view.pixel(u, v)] = static_cast<float>(r / ray(u, v).norm());
    }
  std::vector<std::uint8_t> filled;
  std::vector<float> seen_z;
  const HoleFillCounts counts = fill_holes(z, s, &filled, &seen_z);
  if (view.in_cloud.size() != view.range_m.size()) view.in_cloud.assign(view.range_m.size(), 0);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const std::size_t i = view.pixel(u, v);
      if (!filled[i]) continue;
      const Eigen::Vector3d p_cam = static_cast<double>(z.z_m[i]) * ray(u, v);
      // Seen free only up to the fill's nearer side across a depth edge (hole_fill.hpp); the
      // point itself (the far side) joins the cloud either way.
      const bool edge = seen_z[i] < z.z_m[i];
      view.range_m[i] = static_cast<float>(static_cast<double>(seen_z[i]) * ray(u, v).norm());
      view.in_cloud[i] = !edge;
      cloud.p_m.push_back((view.T_cloud_cam * p_cam).cast<float>());
      if (cloud.has_rgb()) cloud.rgb.push_back(0);
      if (cloud.has_labels()) cloud.label.push_back(kLabelNone);
    }
  return counts.filled_px;
}

}  // namespace pcavr::cloud
