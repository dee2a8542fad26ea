// Force quality on the live 30 Hz Kinect cloud of the work cell (issue 12, point 3), at the
// engine: every 33 ticks a new frame of the synthetic Kinect pipeline (new noise) is indexed, as
// the loop's live camera does. The loop itself cannot show this on the table under the slave
// tool: the arm above the contact shadows it from the camera, the self-filter leaves a hole and
// the proxy finds nothing to rest on there (the seen-free-space constraint and the hole filling
// of issue 12, points 1-2, are what close it). Here the arm stays in its reset pose, away.
// Settings of the shipped scenarios (K = 200 N/m, RR = 3 mm); the HIP on the Touch's encoder grid
// (0.055 mm x mapping gain 5 = 0.275 mm in robot space).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "haptics/engine.hpp"
#include "sensor/frame_pipeline.hpp"

namespace pcavr::haptics {
namespace {

constexpr int kFrames = 12;             // cycled: 12 independent noise draws, 0.4 s of frames
constexpr int kTicksPerFrame = 33;      // 30 Hz at 1 kHz
constexpr double kCount_m = 0.000275;   // one encoder count in robot space
constexpr double kRestDepth_m = 0.003;  // HIP below the rest height: K x 3 mm = 0.6 N

struct Top {
  const char* name;
  double top_z_m, x0_m, x1_m, y_m;
};
const Top kTops[] = {{"table", -0.100, 0.26, 0.14, -0.31},
                     {"red", 0.060, 0.045, 0.075, -0.44},
                     {"blue", 0.020, -0.18, -0.12, -0.58},
                     {"green", 0.100, -0.195, -0.165, -0.37}};

class LiveKinectContact : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim::World world = sim::World::load("scenes/workcell.xml");
    world.reset();
    mj_forward(world.model(), world.data());
    sensor::PipelineSettings s = sensor::load_pipeline_settings("config/sensor/kinect_v1.yaml");
    s.ground_truth = false;  // as the loop's live camera: registered once
    sensor::FramePipeline pipeline(world, s);
    Rng rng = make_rng(5);
    frames_ = new std::vector<sensor::FrameResult>(kFrames);
    for (auto& f : *frames_) pipeline.process(world, rng, f);
  }
  static void TearDownTestSuite() { delete frames_; }

  static HapticsSettings settings() {
    HapticsSettings s;  // config/haptics.yaml's defaults, the scenarios' regional parameters
    s.regional.stiffness_N_per_m = 200.0;
    s.regional.clearance_m = 0.003;
    return s;
  }
  static double rest_z_m(const HapticsSettings& s, double top_z_m) {
    return top_z_m + s.regional.tool_radius_m + s.regional.clearance_m - kRestDepth_m;
  }
  static double on_grid(double x_m) { return kCount_m * std::round(x_m / kCount_m); }

  // Runs the HIP path hip(k) for `ticks` ticks with a new frame every 33; returns the regional
  // forces of the ticks from `from` on.
  template <class Path>
  static std::vector<Vec3> run(const Path& hip, int ticks, int from, int* contact_ticks) {
    ConstraintModel model(settings());
    ConstraintState st;
    TickOutput out;
    std::vector<Vec3> f;
    *contact_ticks = 0;
    for (int k = 0; k < ticks; ++k) {
      if (k % kTicksPerFrame == 0) {
        const auto& fr = (*frames_)[static_cast<std::size_t>(k / kTicksPerFrame % kFrames)];
        model.update_cloud(fr.cloud, fr.clusters);
      }
      tick(model, st, hip(k), out);
      if (k < from) continue;
      f.push_back(out.f_regional_N);
      *contact_ticks += out.in_contact;
    }
    return f;
  }

  static std::vector<sensor::FrameResult>* frames_;
};
std::vector<sensor::FrameResult>* LiveKinectContact::frames_ = nullptr;

double max_jump_N(const std::vector<Vec3>& f) {
  double j = 0;
  for (std::size_t k = 1; k < f.size(); ++k) j = std::max(j, (f[k] - f[k - 1]).norm());
  return j;
}

// Descends onto each top at 5 cm/s, rests 1.5 s under a still HIP; the last second is measured.
TEST_F(LiveKinectContact, RestingUnderAStillHipGivesASteadyForce) {
  const HapticsSettings s = settings();
  for (const Top& top : kTops) {
    const double x = on_grid(0.5 * (top.x0_m + top.x1_m)), y = on_grid(top.y_m), z = on_grid(rest_z_m(s, top.top_z_m));
    const auto hip = [&](int k) { return Vec3(x, y, on_grid(std::max(z, z + 0.02 - 0.00005 * k))); };
    int contact = 0;
    const std::vector<Vec3> f = run(hip, 1900, 900, &contact);
    double lo = 1e9, hi = 0, sum = 0;
    for (const Vec3& v : f) {
      lo = std::min(lo, v.norm());
      hi = std::max(hi, v.norm());
      sum += v.norm();
    }
    const double mean = sum / static_cast<double>(f.size());
    std::printf("rest live %s: mean %.4f N, peak-to-peak %.4f N (%.1f %%), max jump %.4f N, contact %d/%zu\n", top.name,
                mean, hi - lo, 100 * (hi - lo) / mean, max_jump_N(f), contact, f.size());
    EXPECT_EQ(contact, static_cast<int>(f.size())) << top.name;
    EXPECT_GT(mean, 0.3) << top.name;
    EXPECT_LE(hi - lo, 0.10 * mean) << top.name;
  }
}

// Presses onto each top, then slides along it at 5 cm/s; the slide from 50 ms on is measured.
TEST_F(LiveKinectContact, SlidingAt5cmPerSecondHasNoJumpOver100mN) {
  const HapticsSettings s = settings();
  for (const Top& top : kTops) {
    const double y = on_grid(top.y_m), z = on_grid(rest_z_m(s, top.top_z_m));
    const double dir = top.x1_m > top.x0_m ? 1.0 : -1.0;
    const int press = 400 + 300, slide = static_cast<int>(std::abs(top.x1_m - top.x0_m) / 0.00005);
    const auto hip = [&](int k) {
      const double zk = std::max(z, z + 0.02 - 0.00005 * k);  // 5 cm/s down, then held
      const double xk = top.x0_m + dir * 0.00005 * std::clamp(k - press, 0, slide);
      return Vec3(on_grid(xk), y, on_grid(zk));
    };
    int contact = 0;
    const std::vector<Vec3> f = run(hip, press + slide, press + 50, &contact);
    std::printf("slide live %s: max jump %.4f N, contact %d/%zu\n", top.name, max_jump_N(f), contact, f.size());
    EXPECT_EQ(contact, static_cast<int>(f.size())) << top.name;
    EXPECT_LE(max_jump_N(f), 0.10) << top.name;
  }
}

}  // namespace
}  // namespace pcavr::haptics
