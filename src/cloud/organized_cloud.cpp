#include "cloud/organized_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace pcavr::cloud {

namespace {
const Eigen::Vector3f kNaN3 = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
}

void depth_to_organized(const DepthImage& depth, const RgbImage* rgb, const Intrinsics& K, OrganizedCloud& out,
                        std::string* warning) {
  if (depth.z_m.size() != static_cast<std::size_t>(depth.width) * depth.height)
    throw InputError("depth image: " + std::to_string(depth.z_m.size()) + " values for " +
                     std::to_string(depth.width) + "x" + std::to_string(depth.height) + " pixels");
  if (rgb && (rgb->width != depth.width || rgb->height != depth.height))
    throw InputError("RGB image " + std::to_string(rgb->width) + "x" + std::to_string(rgb->height) +
                     " does not match depth image " + std::to_string(depth.width) + "x" + std::to_string(depth.height));
  const int W = depth.width, H = depth.height;
  out.width = W;
  out.height = H;
  out.p_cam_m.resize(depth.z_m.size());
  out.rgb.assign(rgb ? depth.z_m.size() : 0, 0u);
  out.valid = 0;
  const float ifx = static_cast<float>(1.0 / K.fx_px), ify = static_cast<float>(1.0 / K.fy_px);
  const float cx = static_cast<float>(K.cx_px), cy = static_cast<float>(K.cy_px);
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * W + u;
      const float z = depth.z_m[i];
      if (!(std::isfinite(z) && z > 0)) {
        out.p_cam_m[i] = kNaN3;
        continue;
      }
      out.p_cam_m[i] = Eigen::Vector3f((u - cx) * ifx * z, (v - cy) * ify * z, z);
      ++out.valid;
      if (rgb) {
        const std::uint8_t* c = rgb->rgb.data() + 3 * i;
        out.rgb[i] = (std::uint32_t{c[0]} << 16) | (std::uint32_t{c[1]} << 8) | c[2];
      }
    }
  }
  if (out.valid == 0 && warning)
    *warning = "depth image has no valid reading (all pixels zero, NaN or out of range): the cloud is empty";
}

std::size_t pass_through(OrganizedCloud& cloud, const Eigen::Isometry3d& T_base_cam, const WorkspaceBox& box) {
  const Eigen::Isometry3f T = T_base_cam.cast<float>();
  const Eigen::Vector3f lo = box.min_base_m.cast<float>(), hi = box.max_base_m.cast<float>();
  std::size_t removed = 0;
  for (std::size_t i = 0; i < cloud.p_cam_m.size(); ++i) {
    if (!cloud.is_valid(i)) continue;
    const Eigen::Vector3f p = T * cloud.p_cam_m[i];
    if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) {
      cloud.p_cam_m[i] = kNaN3;
      ++removed;
    }
  }
  cloud.valid -= removed;
  return removed;
}

std::size_t median_filter_5x5x5(const OrganizedCloud& in, OrganizedCloud& out, double bin_m, int min_support) {
  const int W = in.width, H = in.height;
  out.width = W;
  out.height = H;
  out.p_cam_m.resize(in.p_cam_m.size());
  out.rgb = in.rgb;
  out.valid = 0;
  // Depth window of the 5 bins centred on the point: |z - z_c| <= 2.5 bins.
  const float half = static_cast<float>(2.5 * bin_m);
  std::size_t removed = 0;
  float zs[25];
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * W + u;
      const float zc = in.p_cam_m[i].z();
      if (std::isnan(zc)) {
        out.p_cam_m[i] = kNaN3;
        continue;
      }
      int n = 0;
      for (int dv = -2; dv <= 2; ++dv) {
        const int vv = v + dv;
        if (vv < 0 || vv >= H) continue;
        const Eigen::Vector3f* row = in.p_cam_m.data() + static_cast<std::size_t>(vv) * W;
        for (int du = -2; du <= 2; ++du) {
          const int uu = u + du;
          if (uu < 0 || uu >= W) continue;
          const float z = row[uu].z();
          if (std::abs(z - zc) <= half) zs[n++] = z;  // NaN compares false: holes are skipped
        }
      }
      if (n < min_support) {
        out.p_cam_m[i] = kNaN3;
        ++removed;
        continue;
      }
      // Insertion sort of at most 25 values (cheaper than nth_element at this size).
      for (int a = 1; a < n; ++a) {
        const float x = zs[a];
        int b = a - 1;
        while (b >= 0 && zs[b] > x) {
          zs[b + 1] = zs[b];
          --b;
        }
        zs[b + 1] = x;
      }
      const float zm = (n % 2) ? zs[n / 2] : 0.5f * (zs[n / 2 - 1] + zs[n / 2]);
      out.p_cam_m[i] = in.p_cam_m[i] * (zm / zc);  // along the pixel's own ray
      ++out.valid;
    }
  }
  return removed;
}

PointCloud to_base_cloud(const OrganizedCloud& cloud, const Eigen::Isometry3d& T_base_cam,
                         std::vector<std::size_t>* pixel_index) {
  PointCloud out;
  out.frame = "base";
  out.p_m.reserve(cloud.valid);
  if (!cloud.rgb.empty()) out.rgb.reserve(cloud.valid);
  if (pixel_index) {
    pixel_index->clear();
    pixel_index->reserve(cloud.valid);
  }
  const Eigen::Isometry3f T = T_base_cam.cast<float>();
  for (std::size_t i = 0; i < cloud.p_cam_m.size(); ++i) {
    if (!cloud.is_valid(i)) continue;
    const Eigen::Vector3f p = T * cloud.p_cam_m[i];
    if (!p.allFinite()) continue;
    out.p_m.push_back(p);
    if (!cloud.rgb.empty()) out.rgb.push_back(cloud.rgb[i]);
    if (pixel_index) pixel_index->push_back(i);
  }
  return out;
}

}  // namespace pcavr::cloud
