// Benchmarks of the constraint engine (issue 4):
//   BM_IndexBuild/<backend>/<points>  one index build over a ray-cast Kinect table cloud
//   BM_HapticTick/<backend>/<points>  one haptic tick (regional constraint + LAFF, N_max = 5) on a
//                                     HIP path that stays within R_l of obstacle surfaces
// The tick benchmark times every tick and reports its median and 99th percentile (µs) as
// counters tick_median_us / tick_p99_us, besides Google Benchmark's mean time per iteration.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <map>
#include <utility>
#include <memory>
#include <string>
#include <vector>

#include "core/simd.hpp"
#include "haptics/engine.hpp"
#include "haptics/procedural_cloud.hpp"
#include "haptics/surface_kernel.hpp"

namespace {

using namespace pcavr;

const cloud::PointCloud& table_cloud(int points) {
  static std::map<int, cloud::PointCloud> cache;
  auto it = cache.find(points);
  if (it == cache.end()) {
    const int w = points == 76800 ? 320 : 640, h = points == 76800 ? 240 : 480;
    it = cache.emplace(points, testing::kinect_table_cloud(w, h, true, 42)).first;
  }
  return it->second;
}

haptics::HapticsSettings settings_for(const std::string& backend) {
  haptics::HapticsSettings s;
  s.index.backend = backend;
  s.guidance.method = haptics::GuidanceMethod::kLaff;
  s.guidance.prediction_steps = 5;
  // Exploration only (defaults are the figures reported): cell size and guidance method.
  if (const char* c = std::getenv("PCAVR_BENCH_CELL_M")) s.index.cell_size_m = std::atof(c);
  if (const char* g = std::getenv("PCAVR_BENCH_GUIDANCE")) config::parse_enum(g, s.guidance.method);
  return s;
}

// A closed path at 0.4 m/s (0.4 mm per tick, about 3,800 ticks per lap) that stays within R_l = 5 cm of obstacle surfaces:
// around obstacle 2 (box x 0.05..0.20, y -0.10..0.02, z 0..0.10) 2.5 cm off its walls, pressing
// onto its top, past obstacle 5 (box x -0.06..0, y 0.06..0.14) 2 cm off, brushing the cylinder
// (axis (-0.05, 0.22), r 0.04), into the 4 cm gap between the cylinder and obstacle 1 (+x face
// x = -0.13), down onto the table there, and back.
std::vector<Vec3> obstacle_path() {
  const Vec3 A(0.025, -0.04, 0.05), H(0.025, 0.045, 0.06), I(0.02, 0.10, 0.06), J(-0.03, 0.16, 0.06), E(-0.11, 0.20, 0.08);
  const std::vector<Vec3> wp = {A, {0.125, 0.045, 0.05}, {0.225, -0.04, 0.05}, {0.125, -0.125, 0.05}, A,
                                {0.125, -0.04, 0.12}, {0.125, -0.04, 0.105}, {0.025, -0.04, 0.08}, H, I, J, E,
                                {-0.11, 0.20, 0.005}, E, J, I, H, A};
  std::vector<Vec3> p;
  for (std::size_t i = 0; i + 1 < wp.size(); ++i) {
    const int n = std::max(1, static_cast<int>((wp[i + 1] - wp[i]).norm() / 0.0004));
    for (int k = 0; k < n; ++k) p.push_back(wp[i] + (wp[i + 1] - wp[i]) * (double(k) / n));
  }
  return p;
}

void BM_IndexBuild(benchmark::State& state, std::string backend) {
  const auto& c = table_cloud(static_cast<int>(state.range(0)));
  const haptics::IndexSettings is = settings_for(backend).index;
  auto index = cloud::make_spatial_index(cloud::parse_backend(backend, "bench"), is.cell_size_m, is.octree_resolution_m);
  std::vector<std::uint8_t> slot(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) slot[i] = static_cast<std::uint8_t>(c.label[i]);
  for (auto _ : state) {
    const auto st = index->build(c.p_m, slot);
    benchmark::DoNotOptimize(st);
  }
  state.counters["points"] = static_cast<double>(c.size());
}

void BM_HapticTick(benchmark::State& state, std::string backend) {
  const auto& c = table_cloud(static_cast<int>(state.range(0)));
  haptics::ConstraintModel model(settings_for(backend));
  model.set_target_labels({4});
  model.update_cloud(c);
  const auto path = obstacle_path();
  // Share of the path within R_l of an obstacle's points (computed once, outside the timing).
  int near = 0;
  for (const Vec3& h : path)
    near += haptics::nearest_distance(model.index(), model.obstacle_mask(), h, 0.05) <= 0.05;
  haptics::ConstraintState st;
  haptics::TickOutput out;
  std::vector<double> us;
  us.reserve(1 << 20);
  std::size_t k = 0;
  long contacts = 0, predictions = 0, repelled = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    haptics::tick(model, st, path[k], out);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(out);
    if (us.size() < us.capacity()) us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    contacts += out.in_contact;
    predictions += out.predictions;
    repelled += out.f_repulsive_N.squaredNorm() > 0;
    k = (k + 1) % path.size();
  }
  const double ticks = static_cast<double>(us.size());
  // Statistics over whole laps only, so that every back-end is judged on the same queries.
  if (us.size() >= path.size()) us.resize(us.size() / path.size() * path.size());
  state.counters["laps"] = double(us.size()) / double(path.size());
  std::sort(us.begin(), us.end());
  if (!us.empty()) {
    state.counters["tick_median_us"] = us[us.size() / 2];
    state.counters["tick_p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  }
  state.counters["contact_frac"] = ticks > 0 ? double(contacts) / ticks : 0;
  state.counters["pred_per_tick"] = ticks > 0 ? double(predictions) / ticks : 0;
  state.counters["repel_frac"] = ticks > 0 ? double(repelled) / ticks : 0;
  state.counters["path_within_Rl"] = double(near) / double(path.size());
}

// One build of the implicit-surface kernel (exact: double sums; fast: float per run) over a run of `points` candidates within 6 cm of the
// query, of which those within 5 cm count (as in a guidance query): time per candidate.
void BM_SurfaceKernel(benchmark::State& state, haptics::detail::AccumulateFn kernel, bool precise) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  std::vector<float> x(n), y(n), z(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 0.37 * double(i), r = 0.06 * std::sqrt((double(i) + 0.5) / double(n));
    x[i] = static_cast<float>(r * std::cos(a)), y[i] = static_cast<float>(r * std::sin(a)), z[i] = 0.01f;
  }
  haptics::detail::SurfaceLanes lanes{};
  const float q[3] = {0, 0, 0};
  for (auto _ : state) {
    kernel(lanes, q, 1.0f / 0.05f, true, 0.05f * 0.05f, precise, x.data(), y.data(), z.data(), n);
    benchmark::DoNotOptimize(lanes);
  }
  // Seconds per point (shown with an SI prefix: 1.7n = 1.7 ns).
  state.counters["s_per_point"] = benchmark::Counter(double(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void register_all() {
  for (const auto& [level, fn] : runnable_kernels(haptics::detail::accumulate_baseline(), haptics::detail::accumulate_avx2(),
                                                  haptics::detail::accumulate_avx512()))
    for (const bool precise : {true, false})
      benchmark::RegisterBenchmark(("BM_SurfaceKernel/" + simd_level_name(level) + (precise ? "/exact" : "/fast")).c_str(), BM_SurfaceKernel,
                                   fn, precise)
          ->Arg(16)
          ->Arg(1024);
  for (const std::string b : {"pcavr", "pcl_kdtree", "pcl_octree"}) {
    // Names come out as BM_IndexBuild/<backend>/<points> (the Arg is appended).
    benchmark::RegisterBenchmark(("BM_IndexBuild/" + b).c_str(), BM_IndexBuild, b)
        ->Arg(76800)->Arg(307200)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_HapticTick/" + b).c_str(), BM_HapticTick, b)
        ->Arg(76800)->Arg(307200)->Unit(benchmark::kMicrosecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
