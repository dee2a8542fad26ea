// Force quality of the regional constraint in the closed loop (issue 12, point 3), on the exact
// scene cloud and the static Kinect capture. The live 30 Hz Kinect is tested at the engine
// (tests/haptics/test_contact_quality_live.cpp): in the loop the slave arm above the contact
// shadows the table from the camera, the self-filter leaves a hole under the tool and there is
// nothing to rest on (issue 12, points 1-2).
// A scripted operator holds the stylus rigidly, so the HIP is exactly still while it rests and
// moves along one device axis while it slides (no encoder steps along the surface normal).
//  - Resting under a still HIP: the regional force's peak-to-peak is within 10 % of its mean.
//  - Sliding at 5 cm/s along the table top and along each obstacle's top: no tick-to-tick jump
//    of the regional force over 0.1 N.
// The shipped scenarios' regional settings (K = 200 N/m, RR = 3 mm) with LAFF guidance on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "teleop/loop.hpp"

namespace pcavr::teleop {
namespace {

struct Source {
  const char* name;
  std::vector<std::string> sets;
};

const std::vector<Source>& sources() {
  static const std::vector<Source> s = {
      {"scene", {"cloud.source=scene"}},
      {"kinect_static", {"cloud.source=kinect", "cloud.static_cloud=true"}}};
  return s;
}

constexpr double kSpeed_m_per_s = 0.05;
// The slide is measured from 50 ms after the press ended (the HIP's velocity turns from into the
// surface to along it there; the damping of the press fades with the velocity filter).
constexpr double kSettle_s = 0.05;
constexpr double kRestDepth_m = 0.003;  // HIP below the proxy's rest height: K x 3 mm = 0.6 N
const Vec3 kStart_m(0.15, -0.35, 0.10);  // site S

// A flat top at height top_z_m; the path slides along x from x0 to x1 at y.
struct Top {
  const char* name;
  double top_z_m, x0_m, x1_m, y_m;
};
// Table top; red, blue box tops, green cylinder top (scenes/workcell.xml), slid over their
// middle, farther than the kernel radius from their edges where the box is wide enough.
const Top kTops[] = {{"table", -0.100, 0.26, 0.14, -0.31},
                     {"red", 0.060, 0.045, 0.075, -0.44},
                     {"blue", 0.020, -0.18, -0.12, -0.58},
                     {"green", 0.100, -0.195, -0.165, -0.37}};

double rest_height_m(const Scenario& sc, double top_z_m) {
  return top_z_m + sc.haptics.regional.tool_radius_m + sc.haptics.regional.clearance_m;
}

// Runs waypoints from S at 5 cm/s, then holds the last one for hold_s.
RunResult run_path(const Source& src, const std::vector<Vec3>& points, double hold_s, double* path_s) {
  std::vector<std::string> sets = src.sets;
  sets.push_back("stop_when_done=false");
  Scenario sc = load_scenario("config/scenarios/scripted_through_red_env2.yaml", sets);
  sc.operator_.waypoints_m = points;
  sc.operator_.speed_m_per_s = kSpeed_m_per_s;
  double len = 0;
  for (std::size_t i = 1; i < points.size(); ++i) len += (points[i] - points[i - 1]).norm();
  *path_s = len / kSpeed_m_per_s;
  sc.duration_s = *path_s + hold_s;
  return run_scenario(sc);
}

Scenario shipped() { return load_scenario("config/scenarios/scripted_through_red_env2.yaml"); }

struct Quality {
  double mean_N = 0, peak_to_peak_N = 0, max_jump_N = 0;
  int ticks = 0, contact_ticks = 0;
};

Quality quality(const RunResult& r, double t0_s, double t1_s) {
  Quality q;
  double lo = 1e9, hi = -1e9, sum = 0;
  const TickRecord* prev = nullptr;
  for (const auto& row : r.trajectory) {
    if (row.t_s < t0_s || row.t_s > t1_s) continue;
    const double f = row.f_regional_N.norm();
    lo = std::min(lo, f);
    hi = std::max(hi, f);
    sum += f;
    ++q.ticks;
    q.contact_ticks += row.in_contact;
    if (prev) q.max_jump_N = std::max(q.max_jump_N, (row.f_regional_N - prev->f_regional_N).norm());
    prev = &row;
  }
  q.mean_N = q.ticks ? sum / q.ticks : 0;
  q.peak_to_peak_N = hi - lo;
  return q;
}

void print(const char* what, const Source& s, const Top& top, const Quality& q) {
  std::printf("%s %s %s: mean %.4f N, peak-to-peak %.4f N (%.1f %%), max jump %.4f N, contact %d/%d ticks\n", what,
              s.name, top.name, q.mean_N, q.peak_to_peak_N, q.mean_N > 0 ? 100 * q.peak_to_peak_N / q.mean_N : 0.0,
              q.max_jump_N, q.contact_ticks, q.ticks);
}

class ContactQuality : public ::testing::TestWithParam<int> {};

// Rests on each top under a still HIP for 1.5 s and measures the last second.
TEST_P(ContactQuality, RestingUnderAStillHipGivesASteadyForce) {
  const Source& src = sources()[static_cast<std::size_t>(GetParam())];
  const Scenario sc = shipped();
  for (const Top& top : kTops) {
    const double x = 0.5 * (top.x0_m + top.x1_m), z = rest_height_m(sc, top.top_z_m);
    double path_s = 0;
    const RunResult r = run_path(src, {kStart_m, {x, top.y_m, z + 0.02}, {x, top.y_m, z - kRestDepth_m}}, 1.5, &path_s);
    const Quality q = quality(r, path_s + 0.5, path_s + 1.5);
    print("rest", src, top, q);
    EXPECT_EQ(q.contact_ticks, q.ticks) << src.name << " " << top.name;
    EXPECT_GT(q.mean_N, 0.3) << src.name << " " << top.name;
    EXPECT_LE(q.peak_to_peak_N, 0.10 * q.mean_N) << src.name << " " << top.name;
  }
}

// Presses onto each top, then slides along it at 5 cm/s; measures the slide.
TEST_P(ContactQuality, SlidingAt5cmPerSecondHasNoJumpOver100mN) {
  const Source& src = sources()[static_cast<std::size_t>(GetParam())];
  const Scenario sc = shipped();
  for (const Top& top : kTops) {
    const double z = rest_height_m(sc, top.top_z_m) - kRestDepth_m;
    const Vec3 a(top.x0_m, top.y_m, z), b(top.x1_m, top.y_m, z);
    double path_s = 0;
    const RunResult r = run_path(src, {kStart_m, a + Vec3(0, 0, 0.02), a, b}, 0.2, &path_s);
    const double slide_s = (b - a).norm() / kSpeed_m_per_s;
    const Quality q = quality(r, path_s - slide_s + kSettle_s, path_s);
    print("slide", src, top, q);
    EXPECT_EQ(q.contact_ticks, q.ticks) << src.name << " " << top.name;
    EXPECT_LE(q.max_jump_N, 0.10) << src.name << " " << top.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Sources, ContactQuality, ::testing::Values(0, 1),
                         [](const ::testing::TestParamInfo<int>& i) { return std::string(sources()[static_cast<std::size_t>(i.param)].name); });

}  // namespace
}  // namespace pcavr::teleop
