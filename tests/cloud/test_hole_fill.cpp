// Hole filling of depth images (cloud/hole_fill.hpp) on analytic scenes: no phantom surface
// bridges a depth edge, a hole on a slanted plane is filled onto the plane, wide holes stay.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "cloud/hole_fill.hpp"
#include "core/error.hpp"

namespace pcavr::cloud {
namespace {

const Intrinsics kK{80, 60, 120.0, 120.0, 39.5, 29.5};
constexpr float kNearM = 1.4f, kFarM = 2.0f;  // the box's front face and the plane behind it
constexpr int kBoxU0 = 20, kBoxU1 = 50, kBoxV0 = 15, kBoxV1 = 45;  // box pixels [u0, u1) x [v0, v1)

DepthImage flat(float z) {
  DepthImage d;
  d.width = kK.width;
  d.height = kK.height;
  d.z_m.assign(static_cast<std::size_t>(d.width) * d.height, z);
  return d;
}

float& at(DepthImage& d, int u, int v) { return d.z_m[static_cast<std::size_t>(v) * d.width + u]; }

// A near box in front of a far plane, with Gaussian depth noise of sigma_m (seeded).
DepthImage box_scene(float sigma_m, unsigned seed) {
  DepthImage d = flat(kFarM);
  std::mt19937 gen(seed);
  std::normal_distribution<float> noise(0.0f, sigma_m);
  for (int v = 0; v < d.height; ++v)
    for (int u = 0; u < d.width; ++u) {
      const bool box = u >= kBoxU0 && u < kBoxU1 && v >= kBoxV0 && v < kBoxV1;
      at(d, u, v) = (box ? kNearM : kFarM) + (sigma_m > 0 ? noise(gen) : 0.0f);
    }
  return d;
}

void punch(DepthImage& d, int u0, int u1, int v0, int v1, float value = 0.0f) {
  for (int v = v0; v < v1; ++v)
    for (int u = u0; u < u1; ++u) at(d, u, v) = value;
}

// Depth of the plane n . p = dist_m seen through pixel (u, v).
float plane_depth(const Eigen::Vector3d& n, double dist_m, int u, int v) {
  const Eigen::Vector3d ray((u - kK.cx_px) / kK.fx_px, (v - kK.cy_px) / kK.fy_px, 1.0);
  return static_cast<float>(dist_m / n.dot(ray));
}

DepthImage slanted_plane(double tilt_deg) {
  DepthImage d = flat(0.0f);
  const double t = tilt_deg * M_PI / 180.0;
  const Eigen::Vector3d n(std::sin(t), 0.0, -std::cos(t));  // tilted about the camera's y axis
  for (int v = 0; v < d.height; ++v)
    for (int u = 0; u < d.width; ++u) at(d, u, v) = plane_depth(n, -1.5 * std::cos(t), u, v);
  return d;
}

HoleFillSettings with(HoleFillMethod m) {
  HoleFillSettings s;
  s.method = m;
  s.max_hole_px = 8;  // the analytic holes are up to 8 px wide
  return s;
}

// Filled pixels of a hole across the box's right edge (u = kBoxU1) that lie in front of the
// far side by more than tol_m: a phantom bridge (the near side itself counts as a bridge too:
// the hole's far part would grow the box).
int bridge_pixels(const DepthImage& d, const std::vector<std::uint8_t>& filled, float tol_m) {
  int n = 0;
  for (std::size_t p = 0; p < d.z_m.size(); ++p)
    if (filled[p] && d.z_m[p] < kFarM - tol_m) ++n;
  return n;
}

TEST(HoleFill, WithoutCountingRegionsTheFillAndPixelCountsAreTheSame) {
  DepthImage a = box_scene(0.002f, 4);
  punch(a, kBoxU1 - 3, kBoxU1 + 3, 20, 24);
  punch(a, 5, 8, 5, 7);
  DepthImage b = a;
  std::vector<std::uint8_t> fa, fb;
  const HoleFillCounts ca = fill_holes(a, with(HoleFillMethod::kFarSide), &fa);
  const HoleFillCounts cb = fill_holes(b, with(HoleFillMethod::kFarSide), &fb, nullptr, false);
  EXPECT_EQ(ca.holes, 2u);
  EXPECT_EQ(cb.holes, 0u);
  EXPECT_EQ(cb.hole_px, ca.hole_px);
  EXPECT_EQ(cb.filled_px, ca.filled_px);
  EXPECT_EQ(cb.unfilled_px, ca.unfilled_px);
  EXPECT_EQ(b.z_m, a.z_m);
  EXPECT_EQ(fb, fa);
}

TEST(HoleFill, FarSideNeverBridgesADepthEdge) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    DepthImage d = box_scene(0.004f, seed);  // sigma_z of a Kinect at about 1.7 m
    punch(d, kBoxU1 - 3, kBoxU1 + 3, 20, 26);  // straddles the right edge
    punch(d, kBoxU1 - 2, kBoxU1 + 2, kBoxV1 - 2, kBoxV1 + 2);  // straddles the bottom-right corner
    std::vector<std::uint8_t> filled;
    const HoleFillCounts c = fill_holes(d, with(HoleFillMethod::kFarSide), &filled);
    ASSERT_EQ(c.hole_px, 36u + 16u);
    EXPECT_EQ(c.holes, 2u);
    EXPECT_EQ(c.filled_px, c.hole_px) << "seed " << seed;
    EXPECT_EQ(bridge_pixels(d, filled, 0.02f), 0) << "seed " << seed;
  }
}

// A fill across a depth edge is the far side's depth for the cloud, but the camera saw its ray
// free only up to the near side (the grazing face or the side of the near object the dropout
// hid could lie anywhere between): seen_z is the near side there, the fill on one surface, the
// reading elsewhere and 0 for a hole left unfilled.
TEST(HoleFill, SeenFreeDepthOfAnEdgeFillStopsAtTheNearSide) {
  DepthImage d = box_scene(0.0f, 1);
  punch(d, kBoxU1 - 3, kBoxU1 + 3, 20, 26);  // straddles the right edge
  punch(d, 5, 9, 50, 54);                    // on the far plane alone
  punch(d, 60, 75, 2, 17);                   // too wide to fill
  const DepthImage before = d;
  std::vector<std::uint8_t> filled;
  std::vector<float> seen_z;
  fill_holes(d, with(HoleFillMethod::kFarSide), &filled, &seen_z);
  ASSERT_EQ(seen_z.size(), d.z_m.size());
  int edge_px = 0;
  for (int v = 0; v < d.height; ++v)
    for (int u = 0; u < d.width; ++u) {
      const std::size_t p = static_cast<std::size_t>(v) * d.width + u;
      if (before.z_m[p] > 0) {
        EXPECT_EQ(seen_z[p], before.z_m[p]);
      } else if (!filled[p]) {
        EXPECT_EQ(seen_z[p], 0.0f);
      } else if (u >= kBoxU1 - 3 && u < kBoxU1 + 3 && v >= 20 && v < 26) {
        EXPECT_FLOAT_EQ(d.z_m[p], kFarM);   // the cloud gets the far side, no phantom
        EXPECT_FLOAT_EQ(seen_z[p], kNearM);  // seen free only to the near side
        ++edge_px;
      } else {
        EXPECT_FLOAT_EQ(seen_z[p], d.z_m[p]);  // one surface: the fill is what was seen
      }
    }
  EXPECT_EQ(edge_px, 36);
}

TEST(HoleFill, InpaintPhantomsAcrossADepthEdgeAreCounted) {
  // Not a requirement on cv::inpaint: the count shows why far_side is the default.
  for (auto alg : {InpaintAlgorithm::kTelea, InpaintAlgorithm::kNs}) {
    DepthImage d = box_scene(0.0f, 1);
    punch(d, kBoxU1 - 3, kBoxU1 + 3, 20, 26);
    std::vector<std::uint8_t> filled;
    HoleFillSettings s = with(HoleFillMethod::kInpaint);
    s.inpaint_algorithm = alg;
    const HoleFillCounts c = fill_holes(d, s, &filled);
    EXPECT_EQ(c.filled_px, 36u);
    const int bridge = bridge_pixels(d, filled, 0.02f);
    int between = 0;  // strictly between the sides: a surface that exists on neither
    for (std::size_t p = 0; p < d.z_m.size(); ++p)
      if (filled[p] && d.z_m[p] > kNearM + 0.02f && d.z_m[p] < kFarM - 0.02f) ++between;
    std::printf("inpaint %s: %d of 36 filled pixels in front of the far side, %d between the sides\n",
                alg == InpaintAlgorithm::kTelea ? "telea" : "ns", bridge, between);
  }
}

TEST(HoleFill, FilledDepthIsNeverInFrontOfBothSides) {
  // Random holes on the box scene: a far_side pixel never lies in front of the nearer of the
  // readings around it (here the box, the nearest surface). cv::inpaint's count is printed:
  // Telea's first-order term continues the steep gradient at an edge past both sides.
  for (auto m : {HoleFillMethod::kFarSide, HoleFillMethod::kInpaint}) {
    std::mt19937 gen(5);
    std::uniform_int_distribution<int> pos(1, 70), size(1, 8);
    int in_front = 0, filled_px = 0;
    for (int trial = 0; trial < 50; ++trial) {
      DepthImage d = box_scene(0.002f, static_cast<unsigned>(trial));
      const int u0 = pos(gen), v0 = pos(gen) % 50 + 1;
      punch(d, u0, std::min(u0 + size(gen), kK.width - 1), v0, std::min(v0 + size(gen), kK.height - 1));
      std::vector<std::uint8_t> filled;
      fill_holes(d, with(m), &filled);
      for (std::size_t p = 0; p < d.z_m.size(); ++p) {
        filled_px += filled[p];
        in_front += filled[p] && d.z_m[p] < kNearM - 0.01f;
      }
    }
    std::printf("%s: %d of %d filled pixels in front of both sides\n",
                m == HoleFillMethod::kFarSide ? "far_side" : "inpaint", in_front, filled_px);
    if (m == HoleFillMethod::kFarSide) {
      EXPECT_EQ(in_front, 0);
    }
  }
}

TEST(HoleFill, HoleOnASlantedPlaneIsFilledOntoThePlaneWithin0p1mm) {
  for (double tilt_deg : {0.0, 45.0, 60.0}) {  // 60 deg: 2.2 cm per pixel, 20 cm across the hole
    const DepthImage truth = slanted_plane(tilt_deg);
    DepthImage d = truth;
    punch(d, 36, 44, 26, 34);  // 8 x 8, the widest filled
    const HoleFillCounts c = fill_holes(d, with(HoleFillMethod::kFarSide));
    EXPECT_EQ(c.filled_px, 64u) << tilt_deg;
    double worst_m = 0;
    for (std::size_t p = 0; p < d.z_m.size(); ++p) worst_m = std::max(worst_m, double(std::abs(d.z_m[p] - truth.z_m[p])));
    std::printf("plane tilted %.0f deg: worst fill error %.4f mm\n", tilt_deg, worst_m * 1e3);
    EXPECT_LE(worst_m, 1e-4) << tilt_deg;
  }
}

TEST(HoleFill, HolesWiderThanMaxHolePxStay) {
  DepthImage d = box_scene(0.0f, 1);
  punch(d, 2, 12, 2, 12);   // 10 x 10 on the far plane
  punch(d, 25, 34, 20, 29);  // 9 x 9 on the box
  HoleFillSettings s = with(HoleFillMethod::kFarSide);
  for (auto m : {HoleFillMethod::kFarSide, HoleFillMethod::kInpaint}) {
    s.method = m;
    DepthImage f = d;
    const HoleFillCounts c = fill_holes(f, s);
    EXPECT_EQ(c.holes, 2u);
    EXPECT_EQ(c.filled_px, 0u);
    EXPECT_EQ(c.unfilled_px, 181u);
    EXPECT_EQ(f.z_m, d.z_m);
  }
  s.max_hole_px = 9;  // now the 9 x 9 hole is small enough
  s.method = HoleFillMethod::kFarSide;
  EXPECT_EQ(fill_holes(d, s).filled_px, 81u);
}

TEST(HoleFill, HolesOpenToTheImageBorderStay) {
  DepthImage d = flat(kFarM);
  punch(d, 0, 3, 0, 3);  // a corner: no reading on one side along either line
  const HoleFillCounts c = fill_holes(d, with(HoleFillMethod::kFarSide));
  EXPECT_EQ(c.filled_px, 0u);
  EXPECT_EQ(c.unfilled_px, 9u);
}

TEST(HoleFill, NaNInfNegativeAndZeroAreHolesAndNeverLeaveAsNonFinite) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  DepthImage d = flat(kFarM);
  at(d, 10, 10) = nan;
  at(d, 20, 10) = inf;
  at(d, 30, 10) = -inf;
  at(d, 40, 10) = -1.0f;
  at(d, 50, 10) = 0.0f;
  punch(d, 5, 35, 30, 58, nan);  // too wide: stays, and leaves as 0
  const HoleFillCounts c = fill_holes(d, with(HoleFillMethod::kFarSide));
  EXPECT_EQ(c.hole_px, 5u + 30u * 28u);
  EXPECT_EQ(c.filled_px, 5u);
  for (int u = 10; u <= 50; u += 10) EXPECT_FLOAT_EQ(at(d, u, 10), kFarM);
  for (float z : d.z_m) ASSERT_TRUE(std::isfinite(z) && z >= 0);
  DepthImage all_nan = flat(nan);
  EXPECT_EQ(fill_holes(all_nan, with(HoleFillMethod::kInpaint)).filled_px, 0u);
  for (float z : all_nan.z_m) ASSERT_EQ(z, 0.0f);
}

TEST(HoleFill, OffCountsButChangesNothing) {
  DepthImage d = box_scene(0.004f, 3);
  punch(d, 10, 13, 10, 13);
  const DepthImage before = d;
  std::vector<std::uint8_t> filled;
  const HoleFillCounts c = fill_holes(d, with(HoleFillMethod::kOff), &filled);
  EXPECT_EQ(c.holes, 1u);
  EXPECT_EQ(c.unfilled_px, 9u);
  EXPECT_EQ(d.z_m, before.z_m);
  EXPECT_EQ(filled, std::vector<std::uint8_t>(d.z_m.size(), 0));
}

TEST(HoleFill, SameInputGivesTheSameBits) {
  for (auto m : {HoleFillMethod::kFarSide, HoleFillMethod::kInpaint}) {
    DepthImage d = box_scene(0.004f, 9);
    std::mt19937 gen(2);
    for (int k = 0; k < 200; ++k) at(d, static_cast<int>(gen() % 80), static_cast<int>(gen() % 60)) = 0.0f;
    DepthImage a = d, b = d;
    std::vector<std::uint8_t> fa, fb;
    fill_holes(a, with(m), &fa);
    fill_holes(b, with(m), &fb);
    EXPECT_EQ(a.z_m, b.z_m);
    EXPECT_EQ(fa, fb);
  }
}

TEST(HoleFill, MismatchedImageSizeIsAnInputError) {
  DepthImage d = flat(1.0f);
  d.z_m.pop_back();
  EXPECT_THROW(fill_holes(d, HoleFillSettings{}), InputError);
  DepthImage empty;
  EXPECT_THROW(fill_holes(empty, HoleFillSettings{}), InputError);
}

}  // namespace
}  // namespace pcavr::cloud
