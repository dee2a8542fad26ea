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
  // Branch-free, so that it vectorises: the holes' pattern made the branches mispredict.
  // |z| <= FLT_MAX is isfinite (NaN fails it); 0 (and -0) are no reading, left as they are.
  const float lo = static_cast<float>(min_m), hi = static_cast<float>(max_m), big = std::numeric_limits<float>::max();
  std::size_t n = 0;
  for (float& z : depth.z_m) {
    const bool reject = z != 0.0f && !(std::abs(z) <= big && z >= lo && z <= hi);
    n += reject;
    z = reject ? 0.0f : z;
  }
  return n;
}

}  // namespace pcavr::sensor
