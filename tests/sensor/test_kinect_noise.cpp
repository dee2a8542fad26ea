// Kinect v1 noise model: axial sigma against sigma_z(z) on a flat target, quantisation, range,
// determinism, and the clean image kept when the noise is off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/simd.hpp"
#include "sensor/kinect_noise.hpp"
#include "sensor/renderer.hpp"
#include "sim/world.hpp"
#include "core/error.hpp"

namespace pcavr::sensor {
namespace {

// A camera looking straight down at a large plane: a flat fronto-parallel target at depth z.
const char* kFlatTarget = R"(
<mujoco model="flat_target">
  <visual><global offwidth="640" offheight="480"/><map znear="0.01" zfar="50"/><quality offsamples="0"/></visual>
  <worldbody>
    <light pos="0 0 5" dir="0 0 -1" directional="true"/>
    <geom name="target" type="plane" size="5 5 0.1" rgba="0.8 0.8 0.8 1" contype="0" conaffinity="0"/>
    <camera name="kinect" pos="0 0 1" xyaxes="1 0 0 0 1 0" fovy="45"/>
  </worldbody>
</mujoco>)";

mjModel* load_inline(const char* xml) {
  const auto path = std::filesystem::temp_directory_path() / "pcavr_flat_target.xml";
  std::ofstream(path) << xml;
  char err[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
  EXPECT_NE(m, nullptr) << err;
  return m;
}

TEST(KinectNoise, AxialStdMatchesSigmaZWithin15PercentAtThreeDistances) {
  mjModel* m = load_inline(kFlatTarget);
  ASSERT_NE(m, nullptr);
  mjData* d = mj_makeData(m);
  {
    OffscreenRenderer r(m, "kinect", 640, 480);
    KinectNoiseSettings s;
    Rng rng = make_rng(42);
    for (double z : {1.0, 2.0, 3.0}) {
      m->cam_pos[2] = z;
      mj_forward(m, d);
      RenderedFrame f;
      r.render(m, d, f);
      cloud::DepthImage noisy;
      apply_kinect_noise(f.depth, r.intrinsics(), s, rng, noisy);
      double sum = 0, sum2 = 0;
      std::size_t n = 0;
      for (std::size_t i = 0; i < noisy.z_m.size(); ++i) {
        if (noisy.z_m[i] <= 0) continue;
        const double e = noisy.z_m[i] - f.depth.z_m[i];
        sum += e;
        sum2 += e * e;
        ++n;
      }
      ASSERT_GT(n, 250000u);
      const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
      const double expect = axial_sigma_m(s, z);
      std::printf("z %.1f m: sd %.2f mm, sigma_z %.2f mm, mean %.3f mm, %zu px\n", z, 1e3 * sd, 1e3 * expect, 1e3 * mean, n);
      EXPECT_NEAR(sd, expect, 0.15 * expect) << "z = " << z;
      EXPECT_LT(std::abs(mean), 0.2 * expect);
    }
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(KinectNoise, QuantisedDepthLiesOnDisparitySteps) {
  KinectNoiseSettings s;
  for (double z : {0.7, 1.3, 2.9}) {
    const double q = quantise_depth_m(s, z);
    EXPECT_LE(std::abs(q - z), 0.5 * disparity_step_m(s, z) * 1.01);
    const double disp = s.baseline_m * s.focal_px / q * s.subpixel;
    EXPECT_NEAR(disp, std::round(disp), 1e-6);
  }
  // The step grows with z^2.
  EXPECT_NEAR(disparity_step_m(s, 2.0) / disparity_step_m(s, 1.0), 4.0, 1e-9);
}

cloud::DepthImage ramp(int W, int H) {
  cloud::DepthImage d;
  d.width = W;
  d.height = H;
  d.z_m.resize(static_cast<std::size_t>(W) * H);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) d.z_m[static_cast<std::size_t>(v) * W + u] = 0.3f + 4.0f * u / W;
  return d;
}

TEST(KinectNoise, OutOfRangeBecomesNoReadingAndOffKeepsCleanDepth) {
  cloud::Intrinsics K{64, 48, 58, 58, 31.5, 23.5};
  const cloud::DepthImage clean = ramp(64, 48);
  KinectNoiseSettings s;
  s.enabled = false;
  Rng rng = make_rng(1);
  cloud::DepthImage out;
  apply_kinect_noise(clean, K, s, rng, out);
  for (std::size_t i = 0; i < clean.z_m.size(); ++i) {
    const float z = clean.z_m[i];
    if (z < s.min_range_m || z > s.max_range_m)
      EXPECT_EQ(out.z_m[i], 0.0f);
    else
      EXPECT_EQ(out.z_m[i], z);
  }
  s.enabled = true;
  apply_kinect_noise(clean, K, s, rng, out);
  for (float z : out.z_m) EXPECT_TRUE(z == 0.0f || (z >= s.min_range_m && z <= s.max_range_m));
}

TEST(KinectNoise, SameSeedGivesIdenticalNoiseDifferentSeedDoesNot) {
  cloud::Intrinsics K{64, 48, 58, 58, 31.5, 23.5};
  const cloud::DepthImage clean = ramp(64, 48);
  KinectNoiseSettings s;
  cloud::DepthImage a, b, c;
  Rng r1 = make_rng(5), r2 = make_rng(5), r3 = make_rng(6);
  apply_kinect_noise(clean, K, s, r1, a);
  apply_kinect_noise(clean, K, s, r2, b);
  apply_kinect_noise(clean, K, s, r3, c);
  EXPECT_EQ(a.z_m, b.z_m);
  EXPECT_NE(a.z_m, c.z_m);
}

TEST(KinectNoise, TwoThreadsGiveTheSameImageAsOne) {
  cloud::Intrinsics K{64, 96, 58, 58, 31.5, 47.5};
  const cloud::DepthImage clean = ramp(64, 96);
  KinectNoiseSettings s;
  cloud::DepthImage a, b;
  std::vector<std::int32_t> sa, sb;
  Rng r1 = make_rng(9), r2 = make_rng(9);
  const NoiseCounts ca = apply_kinect_noise(clean, K, s, r1, a, &sa, 1);
  const NoiseCounts cb = apply_kinect_noise(clean, K, s, r2, b, &sb, 2);
  EXPECT_EQ(a.z_m, b.z_m);
  EXPECT_EQ(sa, sb);
  EXPECT_EQ(ca.valid_out, cb.valid_out);
  EXPECT_EQ(ca.edge_dropouts, cb.edge_dropouts);
}

TEST(KinectNoise, DepthEdgesDropOut) {
  cloud::Intrinsics K{64, 48, 58, 58, 31.5, 23.5};
  cloud::DepthImage clean;
  clean.width = 64;
  clean.height = 48;
  clean.z_m.assign(64 * 48, 1.0f);
  for (int v = 0; v < 48; ++v)
    for (int u = 32; u < 64; ++u) clean.z_m[v * 64 + u] = 2.0f;  // a 1 m step at u = 32
  KinectNoiseSettings s;
  s.lateral_sigma_px = 0;
  Rng rng = make_rng(3);
  cloud::DepthImage out;
  const NoiseCounts c = apply_kinect_noise(clean, K, s, rng, out);
  EXPECT_GT(c.edge_dropouts, 0.5 * 2 * 46 * s.edge_dropout_prob);
  EXPECT_EQ(c.grazing_dropouts, 0u);
}

}  // namespace
}  // namespace pcavr::sensor

namespace pcavr::sensor {
namespace {

// The quantiser in AVX-512 lanes against the SSE2 path, bit for bit: a 640 x 480 ramp with
// steps, and settings that reach its scalar fallback (disparities beyond int32 from depths of
// a nanometre) and its zero branch (noise so large that the depth turns negative).
TEST(KinectNoise, Avx512LanesGiveTheSameBitsAsSse2) {
  if (cpu_simd_level() != SimdLevel::kAvx512) GTEST_SKIP() << "no AVX-512 on this CPU";
  cloud::Intrinsics K{640, 480, 579.4, 579.4, 319.5, 239.5};
  cloud::DepthImage clean = ramp(640, 480);
  for (std::size_t i = 0; i < clean.z_m.size(); i += 97) clean.z_m[i] += 0.3f;  // steps: edges
  KinectNoiseSettings wild;
  wild.min_range_m = 0.0;
  wild.sigma_b_per_m = 5.0;
  cloud::DepthImage tiny = clean;
  for (std::size_t i = 0; i < tiny.z_m.size(); i += 13) tiny.z_m[i] = 1e-9f;
  for (const auto& [s, img] : {std::pair{KinectNoiseSettings{}, clean}, std::pair{wild, tiny}}) {
    cloud::DepthImage a, b;
    Rng r1 = make_rng(3), r2 = make_rng(3);
    set_kinect_noise_wide_lanes(true);
    apply_kinect_noise(img, K, s, r1, a);
    set_kinect_noise_wide_lanes(false);
    apply_kinect_noise(img, K, s, r2, b);
    set_kinect_noise_wide_lanes(true);
    ASSERT_EQ(a.z_m.size(), b.z_m.size());
    EXPECT_EQ(std::memcmp(a.z_m.data(), b.z_m.data(), a.z_m.size() * sizeof(float)), 0);
    EXPECT_GT(std::count_if(a.z_m.begin(), a.z_m.end(), [](float z) { return z > 0; }), 10000);
  }
}

// The pixel pass in AVX-512 lanes against the scalar pass on a rendered frame of the work cell
// (table, obstacles, arm, floor: edges and grazing faces), with NaN and inf readings put in and
// an image width that leaves a tail of 9 pixels per row to the scalar loop: the same readings,
// the same source pixels, the same counts, under the shipped settings and harsher ones.
TEST(KinectNoise, PixelPassLanesKeepTheScalarPassesPixelsSourcesAndCounts) {
  if (cpu_simd_level() != SimdLevel::kAvx512) GTEST_SKIP() << "no AVX-512 on this CPU";
  sim::World world = sim::World::load("scenes/workcell.xml");
  world.reset();
  mj_forward(world.model(), world.data());
  OffscreenRenderer r(world.model(), "kinect", 640, 480);
  RenderedFrame f;
  r.render(world.model(), world.data(), f);
  const int W = 633, H = 480;  // 39 blocks of 16 and 9 left per row
  cloud::DepthImage clean;
  clean.width = W;
  clean.height = H;
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) clean.z_m.push_back(f.depth.at(u, v));
  for (std::size_t i = 0; i < clean.z_m.size(); i += 211) clean.z_m[i] = NAN;
  for (std::size_t i = 5; i < clean.z_m.size(); i += 389) clean.z_m[i] = HUGE_VALF;
  const cloud::Intrinsics K{W, H, 579.4, 579.4, 316.0, 239.5};
  KinectNoiseSettings harsh;
  harsh.lateral_sigma_px = 2.5;
  harsh.edge_dropout_prob = 0.37;
  harsh.edge_jump_m = 0.01;
  harsh.grazing_deg = 55.0;
  for (const KinectNoiseSettings& s : {KinectNoiseSettings{}, harsh}) {
    cloud::DepthImage a, b;
    std::vector<std::int32_t> src_a, src_b;
    Rng r1 = make_rng(9), r2 = make_rng(9);
    set_kinect_noise_wide_lanes(true);
    const NoiseCounts ca = apply_kinect_noise(clean, K, s, r1, a, &src_a);
    set_kinect_noise_wide_lanes(false);
    const NoiseCounts cb = apply_kinect_noise(clean, K, s, r2, b, &src_b);
    set_kinect_noise_wide_lanes(true);
    EXPECT_EQ(std::memcmp(a.z_m.data(), b.z_m.data(), a.z_m.size() * sizeof(float)), 0);
    EXPECT_TRUE(src_a == src_b);
    EXPECT_EQ(ca.valid_in, cb.valid_in);
    EXPECT_EQ(ca.out_of_range, cb.out_of_range);
    EXPECT_EQ(ca.edge_dropouts, cb.edge_dropouts);
    EXPECT_EQ(ca.grazing_dropouts, cb.grazing_dropouts);
    EXPECT_EQ(ca.valid_out, cb.valid_out);
    // Every test of the pass is exercised.
    EXPECT_GT(ca.edge_dropouts, 100u);
    EXPECT_GT(ca.grazing_dropouts, 100u);
    EXPECT_GT(ca.out_of_range, 100u);
    EXPECT_GT(ca.valid_out, 100000u);
  }
}

}  // namespace
}  // namespace pcavr::sensor
