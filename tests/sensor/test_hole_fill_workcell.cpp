// Hole filling on the shipped work cell's Kinect frames, against the clean rendered depth: the
// figures of docs/sensor.md, "Hole filling". Run alone to see them:
//   build/tests/sensor/sensor_hole_fill_workcell
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cloud/hole_fill.hpp"
#include "sensor/frame_pipeline.hpp"

namespace pcavr::sensor {
namespace {

constexpr int kSeeds = 5;
// A fill this far in front of the clean depth is a phantom (the figure; the readings
// themselves are as often 1 cm in front, from noise); 5 cm is the scale of a bridged edge.
constexpr float kPhantomM = 0.01f, kBridgeM = 0.05f;

struct FillStats {
  std::size_t hole_px = 0, filled_px = 0, phantoms = 0, bridges = 0, behind = 0;
  std::vector<float> abs_err_m;
  double fill_ms = 0;  // mean per frame
  double quantile(double q) {
    if (abs_err_m.empty()) return 0;
    const auto k = static_cast<std::ptrdiff_t>(q * static_cast<double>(abs_err_m.size() - 1));
    std::nth_element(abs_err_m.begin(), abs_err_m.begin() + k, abs_err_m.end());
    return abs_err_m[static_cast<std::size_t>(k)];
  }
  double phantom_fraction() const { return filled_px ? double(phantoms) / double(filled_px) : 0; }
  double bridge_fraction() const { return filled_px ? double(bridges) / double(filled_px) : 0; }
};

// The noisy depth and clean depth of kSeeds frames of the work cell (no fill in the pipeline).
const std::vector<FrameResult>& frames() {
  static std::vector<FrameResult> out;
  if (!out.empty()) return out;
  sim::World world = sim::World::load("scenes/workcell.xml");
  world.reset();
  mj_forward(world.model(), world.data());
  PipelineSettings s = load_pipeline_settings("config/sensor/kinect_v1.yaml");
  s.hole_fill.method = cloud::HoleFillMethod::kOff;
  s.ground_truth = false;
  FramePipeline p(world, s);
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Rng rng = make_rng(static_cast<std::uint64_t>(seed));
    out.emplace_back();
    p.process(world, rng, out.back());
  }
  return out;
}

// Fills each frame's noisy depth with `s` and compares the filled pixels with the clean depth
// (pixels whose clean depth has no reading are not scored).
FillStats measure(const cloud::HoleFillSettings& s) {
  FillStats st;
  double seconds = 0;
  for (const FrameResult& r : frames()) {
    cloud::DepthImage d = r.depth;
    std::vector<std::uint8_t> filled;
    const auto t0 = std::chrono::steady_clock::now();
    const cloud::HoleFillCounts c = cloud::fill_holes(d, s, &filled);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    st.hole_px += c.hole_px;
    for (std::size_t p = 0; p < d.z_m.size(); ++p) {
      const float clean = r.clean.depth.z_m[p];
      if (!filled[p] || !(clean > 0)) continue;
      ++st.filled_px;
      st.abs_err_m.push_back(std::abs(d.z_m[p] - clean));
      st.phantoms += d.z_m[p] < clean - kPhantomM;
      st.bridges += d.z_m[p] < clean - kBridgeM;
      st.behind += d.z_m[p] > clean + kPhantomM;
    }
  }
  st.fill_ms = seconds * 1e3 / kSeeds;
  return st;
}

double percent(std::size_t part, std::size_t whole) { return 100.0 * double(part) / double(std::max<std::size_t>(whole, 1)); }

// One line per setting: per frame hole pixels and filled pixels (scored ones), the error of the
// filled depth, the fractions in front by 1 and 5 cm and behind by 1 cm, the fill's time.
void print(const std::string& name, FillStats& st) {
  std::printf("%-20s holes %6zu px  filled %5zu px  |err| median %6.2f mm  p95 %7.1f mm  in front >1 cm %5.2f%%  >5 cm %5.2f%%"
              "  behind >1 cm %5.2f%%  %.2f ms\n",
              name.c_str(), st.hole_px / kSeeds, st.filled_px / kSeeds, st.quantile(0.5) * 1e3, st.quantile(0.95) * 1e3,
              percent(st.phantoms, st.filled_px), percent(st.bridges, st.filled_px), percent(st.behind, st.filled_px),
              st.fill_ms);
}

cloud::HoleFillSettings method(cloud::HoleFillMethod m, cloud::InpaintAlgorithm a = cloud::InpaintAlgorithm::kTelea) {
  cloud::HoleFillSettings s = load_pipeline_settings("config/sensor/kinect_v1.yaml").hole_fill;
  s.method = m;
  s.inpaint_algorithm = a;
  return s;
}

TEST(HoleFillWorkcell, ReadingsThemselvesAgainstCleanDepth) {
  // The noise floor: how the Kinect's own readings compare with the clean depth.
  FillStats st;
  for (const FrameResult& r : frames())
    for (std::size_t p = 0; p < r.depth.z_m.size(); ++p) {
      const float z = r.depth.z_m[p], clean = r.clean.depth.z_m[p];
      if (!(z > 0) || !(clean > 0)) continue;
      ++st.filled_px;
      st.abs_err_m.push_back(std::abs(z - clean));
      st.phantoms += z < clean - kPhantomM;
      st.bridges += z < clean - kBridgeM;
      st.behind += z > clean + kPhantomM;
    }
  print("readings (no fill)", st);
  EXPECT_GT(st.filled_px, 100000u);
}

TEST(HoleFillWorkcell, FarSideHasFewerPhantomsThanInpaint) {
  FillStats far = measure(method(cloud::HoleFillMethod::kFarSide));
  FillStats telea = measure(method(cloud::HoleFillMethod::kInpaint, cloud::InpaintAlgorithm::kTelea));
  FillStats ns = measure(method(cloud::HoleFillMethod::kInpaint, cloud::InpaintAlgorithm::kNs));
  print("far_side", far);
  print("inpaint telea", telea);
  print("inpaint ns", ns);
  ASSERT_GT(far.filled_px, 1000u);
  // The same pixels, compared like for like (inpaint leaves the few it paints to <= 0 unfilled).
  EXPECT_NEAR(double(telea.filled_px), double(far.filled_px), 0.01 * double(far.filled_px));
  EXPECT_LT(far.phantom_fraction(), telea.phantom_fraction());
  EXPECT_LT(far.phantom_fraction(), ns.phantom_fraction());
  EXPECT_LT(far.bridge_fraction(), telea.bridge_fraction());
  EXPECT_LT(far.bridge_fraction(), ns.bridge_fraction());
}

TEST(HoleFillWorkcell, MaxHolePxAndEdgeJumpSweep) {
  // How far_side's figures move with its two settings (docs/sensor.md picks the defaults).
  for (int max_px : {2, 4, 8, 16})
    for (double jump_m : {0.01, 0.02, 0.05, 0.10}) {
      cloud::HoleFillSettings s = method(cloud::HoleFillMethod::kFarSide);
      s.max_hole_px = max_px;
      s.edge_jump_m = jump_m;
      FillStats st = measure(s);
      print("far_side " + std::to_string(max_px) + " px " + std::to_string(int(jump_m * 100)) + " cm", st);
      EXPECT_LT(st.phantom_fraction(), 0.5);
    }
}

}  // namespace
}  // namespace pcavr::sensor
