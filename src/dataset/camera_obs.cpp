#include "dataset/camera_obs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/json.hpp"
#include "core/rounding.hpp"
#include "sensor/frame_pipeline.hpp"

namespace pcavr::dataset {

namespace {

void push_pose(std::vector<double>& out, const Iso3& T) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out.push_back(T.matrix()(r, c));
}

std::mutex pool_mutex;
std::optional<CameraData> pooled;  // the last episode's arrays, emptied

// `d` emptied of its frames, its large arrays' capacity kept (a moved-to vector keeps it).
void clear_frames(CameraData& d) {
  CameraData fresh;
  const auto take = [](auto& to, auto& from) {
    to = std::move(from);
    to.clear();
  };
  take(fresh.rgb, d.rgb);
  take(fresh.depth_mm, d.depth_mm);
  take(fresh.cloud_depth_mm, d.cloud_depth_mm);
  take(fresh.labels, d.labels);
  take(fresh.cloud_points_m, d.cloud_points_m);
  take(fresh.cloud_labels, d.cloud_labels);
  take(fresh.cloud_pixel, d.cloud_pixel);
  d = std::move(fresh);
}

// depth_to_mm of one reading: the lanes' arithmetic, and the row's rest.
std::uint16_t depth_mm_one(float z) {
  const bool reading = z > 0.0f && z <= std::numeric_limits<float>::max();
  const double x = reading ? std::min(static_cast<double>(z) * 1000.0, 65535.0) : 0.0;
  const int t = static_cast<int>(x);  // toward zero; x - t is exact
  return static_cast<std::uint16_t>(t + (x - t >= 0.5 ? 1 : 0));  // halves away from zero, as lround
}

}  // namespace

void depth_to_mm(const float* z_m, std::size_t n, std::uint16_t* mm) {
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128 zero = _mm_setzero_ps(), fmax = _mm_set1_ps(std::numeric_limits<float>::max());
  const __m128d k = _mm_set1_pd(1000.0), cap = _mm_set1_pd(65535.0), half = _mm_set1_pd(0.5);
  const auto rounded = [&](__m128 z2) {  // lanes 0, 1 of z2 -> two int32 in lanes 0, 1
    const __m128d x = _mm_min_pd(_mm_mul_pd(_mm_cvtps_pd(z2), k), cap);
    const __m128i t = _mm_cvttpd_epi32(x);
    const __m128d up = _mm_cmpge_pd(_mm_sub_pd(x, _mm_cvtepi32_pd(t)), half);
    return _mm_sub_epi32(t, _mm_shuffle_epi32(_mm_castpd_si128(up), _MM_SHUFFLE(3, 3, 2, 0)));  // -(-1) = +1
  };
  const __m128i bias = _mm_set1_epi32(32768);
  for (; i + 4 <= n; i += 4) {
    const __m128 z = _mm_loadu_ps(z_m + i);
    const __m128 zs = _mm_and_ps(z, _mm_and_ps(_mm_cmpgt_ps(z, zero), _mm_cmple_ps(z, fmax)));  // NaN, inf, <= 0: 0
    const __m128i v = _mm_unpacklo_epi64(rounded(zs), rounded(_mm_movehl_ps(zs, zs)));
    // 0..65535 to uint16 with SSE2's signed pack: shifted down by 32768 and back.
    const __m128i p = _mm_xor_si128(_mm_packs_epi32(_mm_sub_epi32(v, bias), _mm_sub_epi32(v, bias)), _mm_set1_epi16(-32768));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(mm + i), p);
  }
#endif
  for (; i < n; ++i) mm[i] = depth_mm_one(z_m[i]);
}

void recycle_camera_data(CameraData&& d) {
  clear_frames(d);
  const std::lock_guard<std::mutex> lock(pool_mutex);
  pooled = std::move(d);
}

CameraRecorder::CameraRecorder(const sim::World& world, const std::string& settings_yaml, double rate_hz, bool cloud, bool true_labels,
                               std::uint64_t seed, double duration_s)
    : snapshot_(std::make_unique<sim::World>(world.clone())), rate_hz_(rate_hz), rng_(make_rng(seed, 3)),
      frame_(std::make_unique<sensor::FrameResult>()) {
  {
    const std::lock_guard<std::mutex> lock(pool_mutex);
    if (pooled) {
      d_ = std::move(*pooled);
      pooled.reset();
    }
  }
  sensor::PipelineSettings s = sensor::load_pipeline_settings(settings_yaml);
  s.ground_truth = true_labels;  // true labels and a fresh marker registration every frame
  s.seen_free_view = false;      // the constraints' view: not recorded
  s.truth_checks = false;        // the IoU and self-filter counts: not recorded
  pipeline_ = std::make_unique<sensor::FramePipeline>(*snapshot_, s);
  const auto& K = pipeline_->intrinsics();
  d_.width = K.width;
  d_.height = K.height;
  d_.fx_px = K.fx_px;
  d_.fy_px = K.fy_px;
  d_.cx_px = K.cx_px;
  d_.cy_px = K.cy_px;
  d_.cloud = cloud;
  d_.true_labels = true_labels;
  d_.cloud_offsets.push_back(0);
  const std::size_t frames = static_cast<std::size_t>(std::floor(duration_s * rate_hz + 1e-9)) + 1;
  const std::size_t N = static_cast<std::size_t>(K.width) * static_cast<std::size_t>(K.height);
  d_.rgb.reserve(frames * N * 3);
  d_.depth_mm.reserve(frames * N);
  if (true_labels) d_.labels.reserve(frames * N);
  if (cloud) d_.cloud_depth_mm.reserve(frames * N);
  Json names = Json::array();
  for (int b = 0; b < world.model()->nbody; ++b) names.push_back(world.body_name(b));
  d_.body_names_json = names.dump(0);
}

CameraRecorder::~CameraRecorder() = default;

void CameraRecorder::before_tick(const sim::World& world, long tick, double dt_s) {
  // Frame f at t = f / rate: the first tick at or after it.
  const double due_s = static_cast<double>(d_.frames) / rate_hz_;
  if (static_cast<double>(tick) * dt_s + 1e-9 < due_s) return;
  snapshot_->set_state(world.state());  // the tick's state, kinematics recomputed in the copy
  sensor::FrameResult& r = *frame_;
  pipeline_->process(*snapshot_, rng_, r);
  const std::size_t N = static_cast<std::size_t>(d_.width) * static_cast<std::size_t>(d_.height);
  d_.time_s.push_back(world.data()->time);
  d_.tick.push_back(tick);
  // Appended by a resize and indexed stores (capacity is reserved): push_back per pixel checked
  // the capacity at every element.
  const auto grow = [N](auto& v) {
    const std::size_t base = v.size();
    v.resize(base + N);
    return v.data() + base;
  };
  d_.rgb.insert(d_.rgb.end(), r.clean.rgb.rgb.begin(), r.clean.rgb.rgb.end());
  std::uint16_t* depth = grow(d_.depth_mm);
  depth_to_mm(r.filled_depth.z_m.data(), N, depth);
  if (d_.true_labels) {
    std::int16_t* labels = grow(d_.labels);
    const std::int32_t* id = r.body_id.id.data();
    for (std::size_t i = 0; i < N; ++i) labels[i] = static_cast<std::int16_t>(id[i]);
  }
  push_pose(d_.T_base_cam_true, r.T_base_cam_true);
  push_pose(d_.T_base_cam_est, r.T_base_cam_est);
  d_.marker_found.push_back(r.marker_found ? 1 : 0);
  if (d_.cloud) {
    // The depth of each point along the optical axis of the estimated camera pose it was built with.
    std::uint16_t* cloud_depth = grow(d_.cloud_depth_mm);
    std::fill_n(cloud_depth, N, 0);
    // z of T_cam_base p only, its row in the product's own order ((a + b) + c) + t.
    const Iso3 T_cam_base = r.T_base_cam_est.inverse();
    const Eigen::RowVector3d Rz = T_cam_base.linear().row(2);
    const double tz = T_cam_base.translation().z();
    for (std::size_t k = 0; k < r.cloud.size(); ++k) {
      const Eigen::Vector3f& p = r.cloud.p_m[k];
      const double z = Rz(0) * static_cast<double>(p.x()) + Rz(1) * static_cast<double>(p.y()) + Rz(2) * static_cast<double>(p.z()) + tz;
      cloud_depth[r.cloud_pixel[k]] = static_cast<std::uint16_t>(std::clamp(lround_half_away(z * 1000.0), 0L, 65535L));
    }
    const std::size_t P = r.cloud.size(), base = d_.cloud_pixel.size();
    d_.cloud_points_m.resize(3 * (base + P));
    d_.cloud_labels.resize(base + P);
    for (std::size_t k = 0; k < P; ++k) {
      const auto& p = r.cloud.p_m[k];
      float* q = &d_.cloud_points_m[3 * (base + k)];
      q[0] = p.x();
      q[1] = p.y();
      q[2] = p.z();
      d_.cloud_labels[base + k] = r.cloud.has_labels() ? r.cloud.label[k] : -1;
    }
    d_.cloud_pixel.insert(d_.cloud_pixel.end(), r.cloud_pixel.begin(), r.cloud_pixel.begin() + static_cast<std::ptrdiff_t>(P));
    d_.cloud_offsets.push_back(static_cast<long long>(d_.cloud_pixel.size()));
  }
  ++d_.frames;
}

}  // namespace pcavr::dataset
