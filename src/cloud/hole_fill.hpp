#pragma once
// Filling small holes of a depth image before the organised cloud is built (docs/sensor.md,
// "Hole filling"). Kinect dropouts sit mostly on depth edges, where one side of a hole is the
// near object and the other the surface behind it: interpolating across such a hole would build
// a phantom surface bridging the edge. `far_side` therefore fills a hole from its farther side
// wherever its two sides differ by a depth edge, and interpolates only between sides that lie on
// one continuing surface. `inpaint` (OpenCV's cv::inpaint) is kept for comparison. Holes wider
// than max_hole_px stay holes, for the seen-free-space constraint to forbid.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cloud/rgbd.hpp"
#include "core/config.hpp"

namespace pcavr::cloud {

enum class HoleFillMethod { kFarSide, kInpaint, kOff };
inline constexpr config::EnumNames<HoleFillMethod, 3> kHoleFillMethodNames{
    {{HoleFillMethod::kFarSide, "far_side"}, {HoleFillMethod::kInpaint, "inpaint"}, {HoleFillMethod::kOff, "off"}}};
constexpr const auto& enum_names(HoleFillMethod) { return kHoleFillMethodNames; }

enum class InpaintAlgorithm { kTelea, kNs };  // cv::INPAINT_TELEA, cv::INPAINT_NS
inline constexpr config::EnumNames<InpaintAlgorithm, 2> kInpaintAlgorithmNames{
    {{InpaintAlgorithm::kTelea, "telea"}, {InpaintAlgorithm::kNs, "ns"}}};
constexpr const auto& enum_names(InpaintAlgorithm) { return kInpaintAlgorithmNames; }

struct HoleFillSettings {
  HoleFillMethod method = HoleFillMethod::kFarSide;
  // A hole pixel is filled only along a row or column on which the hole is at most this wide
  // (and has a reading on both sides); wider holes, and holes open to the image border, stay.
  int max_hole_px = 4;
  // Two sides of a hole whose depths differ by more than this (after continuing the sides'
  // slopes across the hole) are a depth edge: the hole takes the farther side's depth.
  double edge_jump_m = 0.02;
  InpaintAlgorithm inpaint_algorithm = InpaintAlgorithm::kTelea;
  double inpaint_radius_px = 3.0;

  template <class V>
  void visit(V& v) {
    v("method", method, "far_side (fill from the farther side), inpaint (cv::inpaint) or off");
    v("max_hole_px", max_hole_px, "widest hole filled, along a row or column (px)", config::Range{1, 64});
    v("edge_jump_m", edge_jump_m, "depth difference across a hole that makes it a depth edge (m)",
      config::Range{0.001, 1.0});
    v("inpaint_algorithm", inpaint_algorithm, "inpaint only: telea or ns");
    v("inpaint_radius_px", inpaint_radius_px, "inpaint only: neighbourhood radius (px)", config::Range{1.0, 20.0});
  }
};

struct HoleFillCounts {
  std::size_t holes = 0;        // 4-connected regions of pixels without a reading
  std::size_t hole_px = 0;      // pixels without a reading before the fill
  std::size_t filled_px = 0;    // of those, filled
  std::size_t unfilled_px = 0;  // of those, left without a reading (0)
};

// Fills the small holes of `depth` in place. A hole is a pixel whose depth is 0, negative, NaN
// or infinite; unfilled holes leave as 0. `filled` (if given) becomes one byte per pixel, 1
// where the depth was filled. `off` changes nothing but still counts the holes. Deterministic.
// `seen_z` (if given) becomes per pixel the depth up to which the ray is seen free: the reading,
// or the fill where it continues one surface; for a pixel filled across a depth edge, the
// nearer side's depth (the fill is the far side, for the cloud: no phantom surface; the camera
// did not see how far free space reaches along that ray); 0 for a hole left unfilled.
// `count_regions` false leaves HoleFillCounts::holes 0 (its labelling of the whole image is
// skipped: a dataset does not record it); the fill and the other counts are the same.
// InputError when the image's size does not match its width and height.
HoleFillCounts fill_holes(DepthImage& depth, const HoleFillSettings& s, std::vector<std::uint8_t>* filled = nullptr,
                          std::vector<float>* seen_z = nullptr, bool count_regions = true);

}  // namespace pcavr::cloud
