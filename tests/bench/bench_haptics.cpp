// Benchmarks of the constraint engine (issue 4):
//   BM_IndexBuild/<backend>/<points>  one index build over a ray-cast Kinect table cloud
//   BM_HapticTick/<backend>/<points>  one haptic tick (regional constraint + LAFF, N_max = 5) on a
//                                     HIP path that stays within R_l of obstacle surfaces
// The tick benchmark times every tick and reports its median and 99th percentile (µs) as
// counters tick_median_us / tick_p99_us, besides Google Benchmark's mean time per iteration.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "haptics/engine.hpp"
#include "haptics/procedural_cloud.hpp"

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
  s.guidance.method = "laff";
  s.guidance.prediction_steps = 5;
  return s;
}

// A closed path around and over obstacle 2 (box x 0.05..0.20, y -0.10..0.02, z 0..0.10) and
// past obstacle 1, 1-3 cm from their faces (within R_l = 5 cm), pressing into the top at times.
std::vector<Vec3> obstacle_path(int n) {
  std::vector<Vec3> p;
  p.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double s = 2 * M_PI * i / n;
    const Vec3 c(0.125, -0.04, 0.10);
    p.emplace_back(c + Vec3(0.10 * std::cos(s), 0.08 * std::sin(s), 0.005 + 0.02 * std::sin(3 * s)));
  }
  return p;
}

void BM_IndexBuild(benchmark::State& state, std::string backend) {
  const auto& c = table_cloud(static_cast<int>(state.range(0)));
  auto index = cloud::make_spatial_index(cloud::parse_backend(backend, "bench"), 0.02, 0.02);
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
  const auto path = obstacle_path(4000);  // 4 s per lap at 1 kHz
  haptics::ConstraintState st;
  haptics::TickOutput out;
  std::vector<double> us;
  us.reserve(1 << 20);
  std::size_t k = 0;
  long contacts = 0, predictions = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    haptics::tick(model, st, path[k], out);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(out);
    if (us.size() < us.capacity()) us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    contacts += out.in_contact;
    predictions += out.predictions;
    k = (k + 1) % path.size();
  }
  std::sort(us.begin(), us.end());
  if (!us.empty()) {
    state.counters["tick_median_us"] = us[us.size() / 2];
    state.counters["tick_p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  }
  state.counters["contact_frac"] = us.empty() ? 0 : double(contacts) / double(us.size());
  state.counters["pred_per_tick"] = us.empty() ? 0 : double(predictions) / double(us.size());
}

void register_all() {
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
