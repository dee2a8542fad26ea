#include "sensor/depth_faults.hpp"

#include <cmath>
#include <limits>

#include "core/rng.hpp"

namespace pcavr::sensor {

std::size_t corrupt_depth(cloud::DepthImage& depth, const FrameFaults& f) {
  std::size_t n = 0;
  switch (f.depth) {
    case FrameFaults::Depth::kNone: return 0;
    case FrameFaults::Depth::kAllInvalid:
      for (float& z : depth.z_m) {
        n += z != 0.0f;
        z = 0.0f;
      }
      return n;
    case FrameFaults::Depth::kNan:
    case FrameFaults::Depth::kValue: {
      const float v = f.depth == FrameFaults::Depth::kNan ? std::numeric_limits<float>::quiet_NaN() : f.value_m;
      Rng rng = make_rng(f.seed, 0xdef417ull);
      for (float& z : depth.z_m) {
        const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // uniform [0, 1), the same on every platform
        if (u < f.fraction) {
          z = v;
          ++n;
        }
      }
      return n;
    }
  }
  return n;
}

std::size_t reject_out_of_range(cloud::DepthImage& depth, double min_m, double max_m) {
  std::size_t n = 0;
  for (float& z : depth.z_m) {
    if (z == 0.0f) continue;
    if (!(std::isfinite(z) && z >= static_cast<float>(min_m) && z <= static_cast<float>(max_m))) {
      z = 0.0f;
      ++n;
    }
  }
  return n;
}

}  // namespace pcavr::sensor
