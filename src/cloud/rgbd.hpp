#pragma once
// Images and camera intrinsics shared by the synthetic sensor and the cloud pipeline. Plain
// row-major arrays, top row first, no OpenCV (OpenCV is used inside .cpp files only).
// Camera frame ("camera"): the optical frame, x right, y down, z forward along the view, metres.
#include <cstdint>
#include <vector>

namespace pcavr::cloud {

// Pinhole intrinsics in pixels; pixel (u, v) has its centre at u, v (so cx = (width - 1) / 2 for
// a centred principal point).
struct Intrinsics {
  int width = 640;
  int height = 480;
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
};

// Metric depth z along the optical axis (m) per pixel; 0 = no reading.
struct DepthImage {
  int width = 0, height = 0;
  std::vector<float> z_m;
  float at(int u, int v) const { return z_m[static_cast<std::size_t>(v) * width + u]; }
};

// 8-bit RGB, 3 bytes per pixel.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

// One integer label per pixel (segmentation: MuJoCo body or geom id, -1 = background).
struct LabelImage {
  int width = 0, height = 0;
  std::vector<std::int32_t> id;
};

}  // namespace pcavr::cloud
