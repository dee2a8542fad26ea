// Benchmarks of the constraint engine (issue 4):
//   BM_IndexBuild/<backend>/<points>  one index build over a ray-cast Kinect table cloud
//   BM_HapticTick/<backend>/<points>  one haptic tick (regional constraint + LAFF, N_max = 5) on a
//                                     HIP path that stays within R_l of obstacle surfaces
// The tick benchmark times every tick and reports its median and 99th percentile (µs) as
// counters tick_median_us / tick_p99_us, besides Google Benchmark's mean time per iteration.
// Issue 14, benchmarks that look like the work, on a Kinect-like cloud (haptics/kinect_like_cloud.hpp:
// camera at the origin, table and boxes at 0.6-1.0 m, floor, far wall, the Kinect depth model,
// dropouts) and on the work cell's own synthetic-Kinect cloud:
//   BM_HapticTick/<backend>/<pixels>/<path>         pixels 76800 (320x240) or 307200 (640x480)
//   BM_HapticTick/<backend>/kinect_workcell/<path>  the cloud of KinectCloudEngine.* (slide, push)
//   BM_HapticTick/pcavr/kinect_workcell_seen_free/<path>  the same with the seen-free-space constraint
//   BM_HapticTick/pcavr/kinect_workcell_tool_body/<path>  the same with the tool's body above the tip too
// with path tour (the path above), slide, push or corner (see the path functions). These run a
// fixed number of whole laps (the same ticks for every back-end) after an untimed lead-in, and
// report tick_median_us, tick_mean_us, tick_p99_us, contact_frac and max_hip_proxy_m.
//   BM_IndexBuild/<backend>/frame_{wall_3m,wall_9.5m,far_10m}  the build on capture-like frames
//   BM_IndexKeys/<build>/frame_{wall_3m,far_10m}  the build's bounds and keys passes alone, in each
//                                                 instruction-set build this CPU runs
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <memory>
#include <string>
#include <vector>

#include "cloud/index_pass.hpp"
#include "core/heap_reuse.hpp"
#include "haptics/kinect_like_cloud.hpp"
#include "core/files.hpp"
#include "core/simd.hpp"
#include "haptics/engine.hpp"
#include "sensor/frame_pipeline.hpp"
#include "sim/tool_body.hpp"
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

// Issue 14: the index build on frames that look like a capture: the Kinect-like 640x480 frame
// with its far wall at 3 m or 9.5 m beyond the table, its dropouts kept as NaN points, as an
// organised cloud hands them over. The Kinect's depth model drops what lies beyond 4 m (the cloud
// reaches 4.4 or 5.0 m). frame_far_10m: the depth model keeps readings to 10 m and the room has
// no floor in view, so the upper part of the frame sees the wall 9.5 m away (the cloud spans
// 0.5-10 m; counters farthest_m and bbox_m3).
struct CaptureFrame {
  testing::KinectLikeCloud k;
  std::vector<Eigen::Vector3f> p;  // k's points, then NaN for its dropouts
  std::vector<std::uint8_t> slot;
};
CaptureFrame capture_frame(double wall_y_m, double max_range_m) {
  testing::KinectLikeScene scene;
  scene.wall_y_m = wall_y_m;
  scene.max_range_m = max_range_m;
  if (max_range_m > 4.0) scene.floor_z_m = -1e6;
  CaptureFrame f{testing::kinect_like_cloud(640, 480, 42, scene), {}, {}};
  f.p = f.k.cloud.p_m;
  f.slot.assign(f.k.cloud.label.begin(), f.k.cloud.label.end());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = f.p.size(); i < f.k.pixels; ++i) {
    f.p.emplace_back(nan, nan, nan);
    f.slot.push_back(0);
  }
  return f;
}

void BM_IndexBuildFrame(benchmark::State& state, std::string backend, double wall_y_m, double max_range_m) {
  const CaptureFrame f = capture_frame(wall_y_m, max_range_m);
  const testing::KinectLikeCloud& k = f.k;
  const haptics::IndexSettings is = settings_for(backend).index;
  auto index = cloud::make_spatial_index(cloud::parse_backend(backend, "bench"), is.cell_size_m, is.octree_resolution_m);
  cloud::IndexBuildStats st;
  for (auto _ : state) {
    st = index->build(f.p, f.slot);
    benchmark::DoNotOptimize(st);
  }
  float far = 0;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
  for (const auto& q : k.cloud.p_m) far = std::max(far, q.norm()), lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  state.counters["points"] = static_cast<double>(st.points);
  state.counters["bbox_m3"] = static_cast<double>((hi - lo).prod());
  state.counters["nan_points"] = static_cast<double>(k.pixels - k.cloud.size());
  state.counters["farthest_m"] = far;
}

// The index build's first two per-point passes (cloud/index_pass.hpp) in each build this CPU runs,
// on a capture-like frame: the cloud's bounds, then the cell keys and segment bits in blocks of
// 512 points, as VoxelHashIndex::build calls them (the scatter and boxes passes are not in it).
void BM_IndexKeys(benchmark::State& state, cloud::detail::IndexPassFns fn, double wall_y_m, double max_range_m) {
  const CaptureFrame f = capture_frame(wall_y_m, max_range_m);
  const float* p = f.p.data()->data();
  const std::size_t n = f.p.size();
  constexpr std::size_t kBlock = 512;
  std::uint64_t key[kBlock], start[kBlock / 64], cont[kBlock / 64];
  const float inv_cell = static_cast<float>(1.0 / settings_for("pcavr").index.cell_size_m);
  std::uint64_t segments = 0;
  for (auto _ : state) {
    cloud::detail::CloudBounds b;
    fn.bounds(p, f.slot.data(), cloud::kMaxSlots, n, b);
    segments = 0;
    for (std::size_t i = 0; i < n; i += kBlock) {
      const std::size_t m = std::min(kBlock, n - i);
      fn.keys(p + 3 * i, f.slot.data() + i, cloud::kMaxSlots, m, b.lo, inv_cell, key, start, cont);
      for (std::size_t w = 0; w < (m + 63) / 64; ++w) segments += static_cast<std::uint64_t>(__builtin_popcountll(start[w]));
    }
    benchmark::DoNotOptimize(segments);
  }
  state.counters["segments"] = static_cast<double>(segments);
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
  state.counters["seen_free_space"] = model.unseen().uses_depth_map() + 2 * model.unseen().uses_support();  // 1 depth map, 2 support
  state.counters["pred_per_tick"] = ticks > 0 ? double(predictions) / ticks : 0;
  state.counters["repel_frac"] = ticks > 0 ? double(repelled) / ticks : 0;
  state.counters["path_within_Rl"] = double(near) / double(path.size());
}

// ---- Issue 14: paths that look like the work, on Kinect-like clouds -------------------------

// A HIP path: `lead_in` runs untimed (from free space onto the path's start), then `lap` repeats.
struct HipPath {
  std::vector<Vec3> lead_in, lap;
  // corner: the lap's ticks [press_begin, press_end) press into the L corner, [slot_begin,
  // slot_end) are in the slot (all 0 for the other paths).
  std::size_t press_begin = 0, press_end = 0, slot_begin = 0, slot_end = 0;
};

// Straight pieces through `wp` at `step_m` per tick (the last waypoint is not repeated).
void append_lines(std::vector<Vec3>& p, const std::vector<Vec3>& wp, double step_m) {
  for (std::size_t i = 0; i + 1 < wp.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::lround((wp[i + 1] - wp[i]).norm() / step_m)));
    for (int k = 0; k < n; ++k) p.push_back(wp[i] + (wp[i + 1] - wp[i]) * (double(k) / n));
  }
}

// slide: the HIP 3 cm inside a surface (normal +z), moving 5 cm/s (0.05 mm per tick)
// along it from `a` to `b` and back; the proxy slides on the surface.
HipPath slide_path(const Vec3& a_on_surface, const Vec3& b_on_surface) {
  HipPath h;
  const Vec3 in(0, 0, -0.03);
  append_lines(h.lead_in, {a_on_surface + Vec3(0, 0, 0.05), a_on_surface + in}, 0.0004);
  append_lines(h.lap, {a_on_surface + in, b_on_surface + in, a_on_surface + in}, 0.00005);
  return h;
}

// push: the proxy rests on a top face (centre `c`, surface z = c.z) while the operator pushes the
// HIP down to 0.5 m behind it at 0.5 m/s, holds 0.5 s and comes back (2.5 s per lap), circling
// 1 cm about the centre at 2 Hz all along (so the resting proxy also slides).
HipPath push_path(const Vec3& c) {
  HipPath h;
  const double rc = 0.011, r = 0.01;
  const int lap = 2500;
  for (int k = 0; k < lap; ++k) {
    const double depth = 0.005 + 0.5 * (k < 1000 ? k / 1000.0 : k < 1500 ? 1.0 : (lap - k) / 1000.0);
    const double a = 2 * M_PI * k / 500.0;
    h.lap.push_back(c + Vec3(r * std::cos(a), r * std::sin(a), rc - depth));
  }
  append_lines(h.lead_in, {h.lap[0] + Vec3(0, 0, 0.05), h.lap[0]}, 0.0004);
  return h;
}

// corner (Kinect-like scene, table frame): (1) into the concave corner of the L wall (its +x
// face, its -y face and the table), the HIP 1 cm past the corner point along each axis (2.1 cm
// past the resting proxy), circling 1 cm there for 1 s while pressing; out again; (2) round the
// slot boxes and into the 3 cm slot between them from its open front, the HIP 1.1 cm under the
// resting height, zig-zagging +-1.5 cm across the slot (1.1 cm past either wall of the 8 mm play)
// every 2 cm while moving 5 cm/s along it, 6 cm in and back out; (3) back to the start.
HipPath corner_path(const testing::KinectLikeScene& sc) {
  HipPath h;
  const Vec3 K = sc.corner_m;
  const Vec3 S1 = K + Vec3(0.05, -0.05, 0.05), P = K + Vec3(-0.01, 0.01, -0.01);
  append_lines(h.lead_in, {S1 + Vec3(0, -0.03, 0.03), S1}, 0.0004);
  append_lines(h.lap, {S1, P}, 0.0002);
  h.press_begin = h.lap.size();
  const Vec3 n = Vec3(1, -1, 1).normalized(), e1 = Vec3(1, 1, 0).normalized(), e2 = n.cross(e1);
  for (int k = 0; k < 1000; ++k) {
    const double a = 2 * M_PI * k / 500.0;
    h.lap.push_back(P + 0.01 * (std::sin(a) * e1 + (1 - std::cos(a)) * e2));
  }
  h.press_end = h.lap.size();
  const double xm = 0.5 * (sc.slot_lo_x + sc.slot_hi_x);
  const Vec3 T1(xm, sc.slot_front_y - 0.04, 0.0), W(S1.x(), T1.y(), 0.05);
  append_lines(h.lap, {P, S1, W, T1}, 0.0002);
  h.slot_begin = h.lap.size();
  for (const int dir : {1, -1}) {
    const int m = 2000;  // 10 cm at 0.05 mm per tick
    for (int k = 0; k < m; ++k) {
      const double s = 0.10 * (dir > 0 ? double(k) / m : 1.0 - double(k) / m);
      h.lap.push_back(Vec3(xm + 0.015 * std::sin(2 * M_PI * s / 0.02), T1.y() + s, T1.z()));
    }
  }
  h.slot_end = h.lap.size();
  append_lines(h.lap, {T1, W, S1}, 0.0002);
  return h;
}

HipPath map_path(HipPath h, const testing::KinectLikeScene& sc) {
  for (auto* v : {&h.lead_in, &h.lap})
    for (Vec3& p : *v) p = sc.to_cloud(p);
  return h;
}

HipPath kinect_like_path(const std::string& name) {
  const testing::KinectLikeScene sc;
  if (name == "tour") return map_path({{}, obstacle_path()}, sc);
  if (name == "slide") return map_path(slide_path(Vec3(0.10, -0.22, 0.0), Vec3(0.25, -0.22, 0.0)), sc);  // on the table
  if (name == "push") return map_path(push_path(Vec3(0.125, -0.04, 0.10)), sc);  // on obstacle 2's top
  return map_path(corner_path(sc), sc);
}

// The work cell (scenes/workcell.xml, base frame): the table top is z = -0.1; obstacle_red is the
// box x 0.02..0.10, y -0.48..-0.40, top z = 0.06.
HipPath workcell_path(const std::string& name) {
  if (name == "slide") return slide_path(Vec3(0.08, -0.66, -0.1), Vec3(0.23, -0.66, -0.1));  // table, in front of the targets
  return push_path(Vec3(0.06, -0.44, 0.06));
}

struct BenchCloud {
  cloud::PointCloud cloud;
  std::vector<cloud::Cluster> clusters;
  cloud::DepthView view;  // kinect_workcell: the frame's depth, for the seen free space
  std::vector<haptics::BodySphere> tool_body;  // kinect_workcell: the wrist and shaft at the home pose
  std::vector<std::int32_t> target_labels;
  std::string error;
};

const BenchCloud& bench_cloud(const std::string& key) {
  static std::map<std::string, BenchCloud> cache;
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  BenchCloud b;
  if (key == "kinect_workcell") {
    // As KinectCloudEngine.* builds it: render, noise, marker registration (0.5 mm touch error),
    // median, segmentation, self-filter; about 79,000 points.
    try {
      sim::World world = sim::World::load(resolve_data_path("scenes/workcell.xml").string());
      world.reset();
      mj_forward(world.model(), world.data());
      sensor::PipelineSettings s = sensor::load_pipeline_settings(resolve_data_path("config/sensor/kinect_v1.yaml").string());
      s.touch_sigma_m = 0.0005;
      sensor::FramePipeline pipeline(world, s);
      Rng rng = make_rng(11);
      sensor::FrameResult frame;
      pipeline.process(world, rng, frame);
      b.cloud = std::move(frame.cloud);
      b.clusters = std::move(frame.clusters);
      b.view = std::move(frame.view);
      for (const auto& t : sim::tool_body_spheres(world, {"ft_sensor_link", "tool_link"}, 0.010))
        b.tool_body.push_back({t.offset_m, t.radius_m});
    } catch (const std::exception& e) {
      b.error = std::string("kinect_workcell cloud: ") + e.what();
    }
  } else {
    const int px = std::stoi(key);
    b.cloud = testing::kinect_like_cloud(px == 76800 ? 320 : 640, px == 76800 ? 240 : 480, 42).cloud;
    b.target_labels = {4};
  }
  return cache.emplace(key, std::move(b)).first->second;
}

void BM_HapticTickPath(benchmark::State& state, std::string backend, std::string cloud_key, std::string path_name,
                       bool seen_free = false, bool tool_body = false) {
  const BenchCloud& c = bench_cloud(cloud_key);
  if (!c.error.empty()) {
    state.SkipWithError(c.error.c_str());
    for (auto _ : state) {
    }
    return;
  }
  // The points alone, or the seen free space as shipped (depth map + support columns).
  haptics::HapticsSettings settings = settings_for(backend);
  if (!seen_free) settings.regional.seen_free_space.mode = haptics::SeenFreeMode::kOff;
  haptics::ConstraintModel model(settings);
  model.set_target_labels(c.target_labels);
  model.update_cloud(c.cloud, c.clusters, seen_free && !c.view.empty() ? &c.view : nullptr);
  if (tool_body) model.set_tool_body(c.tool_body);
  const HipPath path = cloud_key == "kinect_workcell" ? workcell_path(path_name) : kinect_like_path(path_name);
  const std::vector<Vec3>& lap = path.lap;
  int near = 0;
  for (const Vec3& h : lap) near += haptics::nearest_distance(model.index(), model.obstacle_mask(), h, 0.05) <= 0.05;
  haptics::ConstraintState st;
  haptics::TickOutput out;
  for (const Vec3& h : path.lead_in) haptics::tick(model, st, h, out);  // untimed: onto the path's start
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(state.max_iterations));
  std::size_t k = 0;
  long contacts = 0, predictions = 0, slides = 0, press_contacts = 0, press_ticks = 0, slot_contacts = 0, slot_ticks = 0;
  double max_gap = 0, sum_gap = 0, sum_xy = 0, max_gap_at = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    haptics::tick(model, st, lap[k], out);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(out);
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    contacts += out.in_contact;
    predictions += out.predictions;
    slides += out.slide_iterations;
    const double gap = (lap[k] - out.proxy_m).norm();
    if (gap > max_gap) max_gap = gap, max_gap_at = double(k) / double(lap.size());
    sum_gap += gap;
    sum_xy += (lap[k] - out.proxy_m).head<2>().norm();  // slide, push: the lag along the surface (normal +z)
    if (k >= path.press_begin && k < path.press_end) ++press_ticks, press_contacts += out.in_contact;
    if (k >= path.slot_begin && k < path.slot_end) ++slot_ticks, slot_contacts += out.in_contact;
    k = (k + 1) % lap.size();
  }
  const double ticks = static_cast<double>(us.size());
  state.counters["laps"] = ticks / double(lap.size());
  state.counters["points"] = static_cast<double>(model.build_stats().points);
  double sum = 0;
  for (const double u : us) sum += u;
  std::sort(us.begin(), us.end());
  if (!us.empty()) {
    state.counters["tick_median_us"] = us[us.size() / 2];
    state.counters["tick_mean_us"] = sum / ticks;
    state.counters["tick_p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  }
  state.counters["contact_frac"] = ticks > 0 ? double(contacts) / ticks : 0;
  state.counters["seen_free_space"] = model.unseen().uses_depth_map() + 2 * model.unseen().uses_support();  // 1 depth map, 2 support
  state.counters["max_hip_proxy_m"] = max_gap;
  state.counters["mean_hip_proxy_m"] = ticks > 0 ? sum_gap / ticks : 0;
  state.counters["mean_xy_lag_m"] = ticks > 0 ? sum_xy / ticks : 0;
  state.counters["max_gap_at_lap"] = max_gap_at;  // where in the lap (0..1) the HIP was farthest from the proxy
  if (press_ticks) state.counters["contact_frac_press"] = double(press_contacts) / double(press_ticks);  // corner: pressing into the L corner
  if (slot_ticks) state.counters["contact_frac_slot"] = double(slot_contacts) / double(slot_ticks);      // corner: in the slot
  state.counters["slides_per_tick"] = ticks > 0 ? double(slides) / ticks : 0;
  state.counters["pred_per_tick"] = ticks > 0 ? double(predictions) / ticks : 0;
  state.counters["path_within_Rl"] = double(near) / double(lap.size());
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
  for (const auto& [level, fns] :
       runnable_kernels(cloud::detail::index_pass_baseline(), cloud::detail::index_pass_avx2(), cloud::detail::index_pass_avx512())) {
    benchmark::RegisterBenchmark(("BM_IndexKeys/" + simd_level_name(level) + "/frame_wall_3m").c_str(), BM_IndexKeys, fns, 3.0, 4.0)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_IndexKeys/" + simd_level_name(level) + "/frame_far_10m").c_str(), BM_IndexKeys, fns, 8.9, 10.0)
        ->Unit(benchmark::kMillisecond);
  }
  for (const std::string b : {"pcavr", "pcl_kdtree", "pcl_octree"}) {
    // Names come out as BM_IndexBuild/<backend>/<points> (the Arg is appended).
    benchmark::RegisterBenchmark(("BM_IndexBuild/" + b).c_str(), BM_IndexBuild, b)
        ->Arg(76800)->Arg(307200)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_HapticTick/" + b).c_str(), BM_HapticTick, b)
        ->Arg(76800)->Arg(307200)->Unit(benchmark::kMicrosecond);
    for (const double wall : {3.0, 9.5})
      benchmark::RegisterBenchmark(("BM_IndexBuild/" + b + "/frame_wall_" + (wall < 5 ? "3m" : "9.5m")).c_str(),
                                   BM_IndexBuildFrame, b, wall, 4.0)
          ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_IndexBuild/" + b + "/frame_far_10m").c_str(), BM_IndexBuildFrame, b, 8.9, 10.0)
        ->Unit(benchmark::kMillisecond);
  }
  // Issue 14: whole laps, at least 6,000 ticks per run (push: one lap of 2,500, its ticks are
  // slow), the same for every back-end.
  const auto iterations = [](std::size_t lap) {
    return static_cast<benchmark::IterationCount>(lap * (lap >= 2500 ? 1 : (6000 + lap - 1) / lap));
  };
  for (const std::string pts : {"76800", "307200"})
    for (const std::string path : {"tour", "slide", "push", "corner"})
      for (const std::string b : {"pcavr", "pcl_kdtree", "pcl_octree"})
        benchmark::RegisterBenchmark(("BM_HapticTick/" + b + "/" + pts + "/" + path).c_str(), BM_HapticTickPath, b, pts, path, false, false)
            ->Iterations(iterations(kinect_like_path(path).lap.size()))->Unit(benchmark::kMicrosecond);
  for (const std::string path : {"slide", "push"})
    for (const std::string b : {"pcavr", "pcl_kdtree", "pcl_octree"})
      benchmark::RegisterBenchmark(("BM_HapticTick/" + b + "/kinect_workcell/" + path).c_str(), BM_HapticTickPath, b,
                                   std::string("kinect_workcell"), path, false, false)
          ->Iterations(iterations(workcell_path(path).lap.size()))->Unit(benchmark::kMicrosecond);
  // Issue 12: the same ticks with the seen-free-space constraint on the frame's depth map.
  for (const std::string path : {"slide", "push"})
    benchmark::RegisterBenchmark(("BM_HapticTick/pcavr/kinect_workcell_seen_free/" + path).c_str(), BM_HapticTickPath,
                                 std::string("pcavr"), std::string("kinect_workcell"), path, true, false)
        ->Iterations(iterations(workcell_path(path).lap.size()))->Unit(benchmark::kMicrosecond);
  // The tool's body above the tip (wrist F/T sensor, shaft) kept off the points too, as the loop does.
  for (const std::string path : {"slide", "push"})
    benchmark::RegisterBenchmark(("BM_HapticTick/pcavr/kinect_workcell_tool_body/" + path).c_str(), BM_HapticTickPath,
                                 std::string("pcavr"), std::string("kinect_workcell"), path, true, true)
        ->Iterations(iterations(workcell_path(path).lap.size()))->Unit(benchmark::kMicrosecond);
}

}  // namespace

int main(int argc, char** argv) {
  pcavr::keep_freed_memory_for_reuse();
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
