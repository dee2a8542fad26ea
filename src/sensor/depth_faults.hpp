#pragma once
// Faults injected into one camera frame before the cloud pipeline (issue 16): the depth image
// corrupted (every pixel invalid, a burst of NaN, or readings at an out-of-range value) and the
// marker hidden from the registration. The pipeline copes: readings that are not finite or lie
// outside the sensor's range are holes (reject_out_of_range, always applied: the noise model
// never gives such readings, so a frame without faults is unchanged), and a hidden marker keeps
// the last registration (FramePipeline::process).
#include <cstddef>
#include <cstdint>

#include "cloud/rgbd.hpp"

namespace pcavr::sensor {

struct FrameFaults {
  enum class Depth { kNone, kAllInvalid, kNan, kValue };
  Depth depth = Depth::kNone;
  double fraction = 0;        // kNan, kValue: share of the pixels hit (seeded choice)
  float value_m = 0;          // kValue: the reading those pixels get (m)
  std::uint64_t seed = 0;     // which pixels: deterministic per frame
  bool marker_hidden = false;  // the marker is not seen in this frame
};

// Applies the depth part of `f` to `depth`; returns the pixels changed.
std::size_t corrupt_depth(cloud::DepthImage& depth, const FrameFaults& f);
// Readings that are not finite, not positive or outside [min_m, max_m] become holes (0);
// returns how many there were (holes already 0 are not counted).
std::size_t reject_out_of_range(cloud::DepthImage& depth, double min_m, double max_m);

}  // namespace pcavr::sensor
