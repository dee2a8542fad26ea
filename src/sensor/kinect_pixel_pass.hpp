#pragma once
// The Kinect noise model's first pass over a row (kinect_noise.cpp): which pixels keep a reading
// (lateral jitter, range, dropouts at depth edges and at grazing incidence) and from which clean
// pixel, in sixteen AVX-512 lanes. The same float operations as the scalar loop lane by lane, so
// the same pixels, readings and counts.
#include <cstddef>
#include <cstdint>

namespace pcavr::sensor::detail {

// Plain settings (the AVX-512 file must not include Eigen, which rejects -mavx512f without -mfma).
struct PixelPassParams {
  const float* clean;  // the clean depth image, W x H
  int W, H;
  float zmin, zmax, edge, lat, cos2_grazing;
  // The edge dropout's uniform k / 2^24 is below its probability exactly when k is below this.
  std::uint32_t dropout_below;
  const float* ax;  // per column: (u - cx) / fx
  const float* by;  // per row: (v - cy) / fy
};

// One pixel's draws: three normal deviates and the uniform's 24-bit integer (uniform = k / 2^24).
struct PixelDraws {
  const float* n0;
  const float* n1;
  const float* n2;
  const std::uint32_t* k;
};

struct PixelPassCounts {
  std::size_t valid_in = 0, out_of_range = 0, edge_dropouts = 0, grazing_dropouts = 0;
};

// Pixels [0, u_end) of row v, u_end a multiple of 16 chosen by the function (the caller does the
// rest); the survivors appended at `kept` to at (output pixel), src (its clean pixel), zr (clean
// depth there) and gr (its axial deviate, n2). nullptr when not built for this target.
using PixelPassFn = int (*)(const PixelPassParams& p, int v, const PixelDraws& d, std::uint32_t* at, std::uint32_t* src,
                            float* zr, float* gr, std::size_t& kept, PixelPassCounts& c);
PixelPassFn pixel_pass_avx512();

}  // namespace pcavr::sensor::detail
