#include "cloud/organized_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <thread>

#include "cloud/median_kernel.hpp"
#include "core/error.hpp"
#include "core/simd.hpp"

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
  const float ifx = static_cast<float>(1.0 / K.fx_px), ify = static_cast<float>(1.0 / K.fy_px);
  const float cx = static_cast<float>(K.cx_px), cy = static_cast<float>(K.cy_px);
  // Through local pointers and a local count: through `out` they were reloaded and the count
  // stored at every pixel.
  Eigen::Vector3f* const p = out.p_cam_m.data();
  std::uint32_t* const packed = rgb ? out.rgb.data() : nullptr;
  const std::uint8_t* const colour = rgb ? rgb->rgb.data() : nullptr;
  const float* const zs = depth.z_m.data();
  std::size_t valid = 0;
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * W + u;
      const float z = zs[i];
      if (!(std::isfinite(z) && z > 0)) {
        p[i] = kNaN3;
        continue;
      }
      p[i] = Eigen::Vector3f((u - cx) * ifx * z, (v - cy) * ify * z, z);
      ++valid;
      if (packed) {
        const std::uint8_t* c = colour + 3 * i;
        packed[i] = (std::uint32_t{c[0]} << 16) | (std::uint32_t{c[1]} << 8) | c[2];
      }
    }
  }
  out.valid = valid;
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

namespace {

// The fastest build of the median row kernel this CPU runs (all give the same bits).
const detail::MedianRowFn kMedianRow = pick_kernel(detail::median_row_baseline(), detail::median_row_avx2(), detail::median_row_avx512());

}  // namespace

std::size_t median_filter_5x5x5(const OrganizedCloud& in, OrganizedCloud& out, double bin_m, int min_support,
                                int threads) {
  const int W = in.width, H = in.height;
  const std::size_t N = in.p_cam_m.size();
  out.width = W;
  out.height = H;
  out.p_cam_m.resize(N);
  out.rgb = in.rgb;
  out.valid = 0;
  // A contiguous depth image (NaN for holes) with a 2-pixel NaN border and 16 more NaN columns
  // on the right: the kernel reads whole vectors past the last pixel without bounds checks.
  const int P = W + 4 + 16;
  std::vector<float> zpad;
  zpad.assign(static_cast<std::size_t>(P) * (H + 4), std::numeric_limits<float>::quiet_NaN());
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) zpad[static_cast<std::size_t>(v + 2) * P + u + 2] = in.p_cam_m[static_cast<std::size_t>(v) * W + u].z();
  // Depth window of the 5 bins centred on the point: |z - z_c| <= 2.5 bins.
  const float half = static_cast<float>(2.5 * bin_m);
  // Rows v0, v0 + step, ...; every pixel is independent, so the result does not depend on the
  // split, and interleaved rows share the work evenly.
  auto rows = [&](int v0, int step, std::size_t& removed_out, std::size_t& valid_out) {
    std::size_t removed = 0, valid = 0;  // local: the two threads' counters must not share a cache line
    std::vector<float> zm(static_cast<std::size_t>(W));
    std::vector<std::int32_t> n(static_cast<std::size_t>(W));
    for (int v = v0; v < H; v += step) {
      kMedianRow(zpad.data() + static_cast<std::size_t>(v + 2) * P + 2, P, W, half, zm.data(), n.data());
      for (int u = 0; u < W; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * W + u;
        if (n[u] == 0) {  // no centre depth
          out.p_cam_m[i] = kNaN3;
        } else if (n[u] < min_support) {
          out.p_cam_m[i] = kNaN3;
          ++removed;
        } else {
          out.p_cam_m[i] = in.p_cam_m[i] * (zm[u] / in.p_cam_m[i].z());  // along the pixel's own ray
          ++valid;
        }
      }
    }
    removed_out = removed;
    valid_out = valid;
  };
  std::size_t removed[2] = {0, 0}, valid[2] = {0, 0};
  if (threads > 1 && H >= 64) {
    std::thread worker([&] { rows(1, 2, removed[1], valid[1]); });
    rows(0, 2, removed[0], valid[0]);
    worker.join();
  } else {
    rows(0, 1, removed[0], valid[0]);
  }
  out.valid = valid[0] + valid[1];
  return removed[0] + removed[1];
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
