#include "sensor/frame_pipeline.hpp"

#include <algorithm>
#include <cmath>

#include "cloud/arm_volume.hpp"
#include "core/error.hpp"
#include "core/yaml.hpp"

namespace pcavr::sensor {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Every pixel's reading as a range along its ray (kHole where there is none), before any filter:
// a point the pass-through or the median removes was still seen, and so was the space before it.
std::vector<float> reading_ranges(const cloud::OrganizedCloud& raw) {
  std::vector<float> r(raw.p_cam_m.size(), cloud::DepthView::kHole);
  for (std::size_t i = 0; i < r.size(); ++i)
    if (raw.is_valid(i)) r[i] = raw.p_cam_m[i].norm();
  return r;
}

// The camera drops the pixels along a depth edge, and the arm's outline is one: a hole there is
// the arm's own, not unseen space beside it (else the tool would sit in a tube of holes that
// hugs its outline). Holes within `px` pixels of an arm pixel impose nothing, like the arm.
// Elsewhere a pixel filled across a depth edge is seen free only up to `edge_clip_m` (its range
// at the edge's nearer side, 0 where there is none: cloud::fill_holes' seen_z); beside the arm
// the nearer side may be the arm's own outline and the fill's far side stands. Every pixel there
// is flagged (`near_arm`): the nearer side may as well be an obstacle's edge beside the arm (the
// green cylinder's grazing flank next to the tool), and the median mixes the arm's depths into
// its neighbours', so a live frame takes what an earlier frame saw there without the arm
// (teleop/occlusion_memory.hpp).
constexpr int kArmOutline_px = 4;
void release_arm_outline(cloud::DepthView& v, int px, const std::vector<float>& edge_clip_m) {
  const int W = v.K.width, H = v.K.height;
  // Arm pixels within px along the row (a running count over the window), then along the column.
  std::vector<std::uint8_t> near(v.range_m.size(), 0);
  v.near_arm.assign(v.range_m.size(), 0);
  for (int y = 0; y < H; ++y) {
    const float* row = &v.range_m[static_cast<std::size_t>(y) * W];
    int count = 0;
    for (int x = 0; x < std::min(W, px); ++x) count += row[x] == cloud::DepthView::kUnconstrained;
    for (int x = 0; x < W; ++x) {
      if (x + px < W) count += row[x + px] == cloud::DepthView::kUnconstrained;
      if (x - px - 1 >= 0) count -= row[x - px - 1] == cloud::DepthView::kUnconstrained;
      near[static_cast<std::size_t>(y) * W + x] = count > 0;
    }
  }
  std::vector<int> count(static_cast<std::size_t>(W), 0);
  for (int y = 0; y < std::min(H, px); ++y)
    for (int x = 0; x < W; ++x) count[static_cast<std::size_t>(x)] += near[static_cast<std::size_t>(y) * W + x];
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      if (y + px < H) count[static_cast<std::size_t>(x)] += near[static_cast<std::size_t>(y + px) * W + x];
      if (y - px - 1 >= 0) count[static_cast<std::size_t>(x)] -= near[static_cast<std::size_t>(y - px - 1) * W + x];
      const std::size_t i = static_cast<std::size_t>(y) * W + x;
      float& r = v.range_m[i];
      const bool by_arm = count[static_cast<std::size_t>(x)] > 0;
      if (r == cloud::DepthView::kHole && by_arm) r = cloud::DepthView::kUnconstrained;
      if (by_arm && r != cloud::DepthView::kUnconstrained) v.near_arm[i] = 1;
      if (!by_arm && edge_clip_m[i] > 0 && r > edge_clip_m[i] && std::isfinite(r)) {
        r = edge_clip_m[i];
        v.in_cloud[i] = 0;  // the start is no cloud point now: the point constraint does not hold it
      }
    }
  }
}

// The seen-free-space view of the frame: the filtered range where the point survived, the raw
// reading elsewhere, and nothing at the arm's own pixels (the tool is always in its own shadow).
// A pixel the camera reports beyond its range (the Kinect SDK's "too far", which the synthetic
// camera knows from its clean render) proves its ray free up to that range.
cloud::DepthView make_view(const cloud::Intrinsics& K, const Iso3& T_base_cam, std::vector<float> raw_range,
                           const cloud::OrganizedCloud& filtered, const cloud::PointCloud& cloud,
                           const std::vector<std::size_t>& pix_kept, const std::vector<std::size_t>& pix_arm,
                           const std::vector<cloud::Primitive>& arm, const cloud::DepthImage& clean, double max_range_z_m,
                           const cloud::DepthImage& filled, const std::vector<float>& seen_z) {
  cloud::DepthView v;
  v.K = K;
  v.T_cloud_cam = T_base_cam;
  v.range_m = std::move(raw_range);
  v.label.assign(v.range_m.size(), cloud::kLabelNone);
  v.in_cloud.assign(v.range_m.size(), 0);
  for (std::size_t k = 0; k < pix_kept.size(); ++k) {
    const std::size_t i = pix_kept[k];
    v.range_m[i] = filtered.p_cam_m[i].norm();
    v.label[i] = cloud.label[k];
    v.in_cloud[i] = 1;
  }
  for (std::size_t i : pix_arm) v.range_m[i] = cloud::DepthView::kUnconstrained;
  // Pixel (u, row)'s ray (a_u, b_row, 1), its two coordinates from per-column and per-row tables
  // (the same doubles as computed per pixel, without a division of the index per pixel).
  const std::size_t W = static_cast<std::size_t>(K.width);
  std::vector<double> ray_a(W), ray_b(static_cast<std::size_t>(K.height));
  for (int u = 0; u < K.width; ++u) ray_a[static_cast<std::size_t>(u)] = (u - K.cx_px) / K.fx_px;
  for (int row = 0; row < K.height; ++row) ray_b[static_cast<std::size_t>(row)] = (row - K.cy_px) / K.fy_px;
  const auto ray = [&](std::size_t i) { return Eigen::Vector3d(ray_a[i % W], ray_b[i / W], 1.0); };
  // Readings the filters removed (the arm's links above the workspace box, flying pixels at its
  // outline) that lie on the arm impose nothing either. Each is tested where it is computed: no
  // cloud of them is gathered.
  // Only the pixels whose rays may meet the arm are tested (ArmVolume::image_rows).
  if (!arm.empty()) {
    const cloud::ArmVolume arm_volume(arm);
    const cloud::ArmVolume::ImageRows rows = arm_volume.image_rows(K, T_base_cam.inverse());
    for (std::size_t row = 0; row < ray_b.size(); ++row) {
      for (int u = rows.lo[row]; u <= rows.hi[row]; ++u) {
        const std::size_t i = row * W + static_cast<std::size_t>(u);
        if (v.in_cloud[i] || !(v.range_m[i] > 0) || !std::isfinite(v.range_m[i])) continue;
        const Eigen::Vector3d unit = Eigen::Vector3d(ray_a[static_cast<std::size_t>(u)], ray_b[row], 1.0).normalized();
        const Eigen::Vector3f p_base_m = (T_base_cam * (static_cast<double>(v.range_m[i]) * unit)).cast<float>();
        if (arm_volume.contains(p_base_m)) v.range_m[i] = cloud::DepthView::kUnconstrained;
      }
    }
  }
  std::vector<float> edge_clip_m(v.range_m.size(), 0.0f);
  for (std::size_t i = 0; i < edge_clip_m.size() && i < seen_z.size(); ++i)
    if (seen_z[i] > 0 && seen_z[i] < filled.z_m[i]) edge_clip_m[i] = static_cast<float>(seen_z[i] * ray(i).norm());
  release_arm_outline(v, kArmOutline_px, edge_clip_m);
  for (std::size_t row = 0, i = 0; row < ray_b.size(); ++row)
    for (std::size_t u = 0; u < W; ++u, ++i)
      if (v.range_m[i] == cloud::DepthView::kHole && (!(clean.z_m[i] > 0) || clean.z_m[i] > max_range_z_m))
        v.range_m[i] = static_cast<float>(max_range_z_m * Eigen::Vector3d(ray_a[u], ray_b[row], 1.0).norm());
  return v;
}

}  // namespace

cloud::HueSegmentationSettings SegmentationSettings::to_cloud(const std::string& where) const {
  if (hue_deg.size() != classes.size() || tolerance_deg.size() != classes.size())
    throw InputError(where + ": segmentation.classes, hue_deg and tolerance_deg must have the same length (" +
                     std::to_string(classes.size()) + ", " + std::to_string(hue_deg.size()) + ", " +
                     std::to_string(tolerance_deg.size()) + ")");
  cloud::HueSegmentationSettings s;
  s.classes.clear();
  for (std::size_t k = 0; k < classes.size(); ++k) {
    if (!(hue_deg[k] >= 0 && hue_deg[k] < 360) || !(tolerance_deg[k] > 0 && tolerance_deg[k] <= 180))
      throw InputError(where + ": segmentation class '" + classes[k] + "': expected hue in [0, 360) and tolerance in (0, 180] deg");
    const bool target = std::find(target_classes.begin(), target_classes.end(), classes[k]) != target_classes.end();
    s.classes.push_back({classes[k], hue_deg[k], tolerance_deg[k], target});
  }
  for (const auto& t : target_classes)
    if (std::find(classes.begin(), classes.end(), t) == classes.end())
      throw InputError(where + ": segmentation.target_classes names '" + t + "', which is not in segmentation.classes");
  s.min_saturation = min_saturation;
  s.min_value = min_value;
  s.connect_m = connect_m;
  s.min_points = min_points;
  return s;
}

PipelineSettings load_pipeline_settings(const std::string& yaml_path) {
  PipelineSettings s;
  config::load_into(YamlNode::load_file(yaml_path), s);
  if (s.kinect.noise.min_range_m >= s.kinect.noise.max_range_m)
    throw InputError(yaml_path + ": kinect.noise.min_range_m must be below kinect.noise.max_range_m");
  if ((s.workspace_min_base_m.array() >= s.workspace_max_base_m.array()).any())
    throw InputError(yaml_path + ": workspace_min_base_m must be below workspace_max_base_m on every axis");
  s.segmentation.to_cloud(yaml_path);  // validates
  return s;
}

FramePipeline::FramePipeline(const sim::World& world, const PipelineSettings& s)
    : s_(s), seg_(s.segmentation.to_cloud("pipeline settings")),
      renderer_(world.model(), s.kinect.camera, s.kinect.width, s.kinect.height) {
  const mjModel* m = world.model();
  for (int b = 0; b < m->nbody; ++b) {
    const std::string name = world.body_name(b);
    if (name.rfind("obstacle_", 0) == 0 || name.rfind("target_", 0) == 0) objects_.push_back(name);
  }
}

void FramePipeline::process(sim::World& world, Rng& rng, FrameResult& out, const FrameFaults* faults) {
  const mjModel* m = world.model();
  mjData* d = world.data();
  using clock = std::chrono::steady_clock;
  out.warning.clear();
  out.K = renderer_.intrinsics();
  const int W = out.K.width, H = out.K.height;
  const std::size_t N = static_cast<std::size_t>(W) * H;

  // The true body of every pixel: for the checks, and for the ids self-filter.
  const bool need_ids = s_.ground_truth || s_.self_filter == "ids";
  auto t0 = clock::now();
  renderer_.render(m, d, out.clean);
  out.times.render = seconds_since(t0);
  t0 = clock::now();
  cloud::LabelImage body_clean;
  if (need_ids) {
    renderer_.render_segmentation(m, d, body_clean);
    geom_ids_to_bodies(m, body_clean);
  }
  out.times.segmentation_render = seconds_since(t0);

  t0 = clock::now();
  std::vector<std::int32_t> source;
  out.noise = apply_kinect_noise(out.clean.depth, out.K, s_.kinect.noise, rng, out.depth, need_ids ? &source : nullptr, s_.threads);
  out.body_id.width = W;
  out.body_id.height = H;
  out.body_id.id.assign(N, -1);
  // Through local pointers, without branches: through `out` the compiler reloaded the ids'
  // pointer at every pixel.
  std::int32_t* const ids = out.body_id.id.data();
  const std::int32_t* const clean_body = body_clean.id.data();
  if (need_ids)
    for (std::size_t i = 0; i < N; ++i) {
      const std::int32_t from = source[i];
      const std::int32_t b = clean_body[from >= 0 ? static_cast<std::size_t>(from) : 0];
      ids[i] = from >= 0 ? b : -1;
    }
  out.pixels_corrupted = faults ? corrupt_depth(out.depth, *faults) : 0;
  out.readings_rejected = reject_out_of_range(out.depth, s_.kinect.noise.min_range_m, s_.kinect.noise.max_range_m);
  out.times.noise = seconds_since(t0);

  // Hole filling. A filled pixel's true body is the one its ray meets in the clean render when
  // the fill lies on that body's surface (within the edge scale); a fill from the far side of
  // an edge is a point of the surface behind, whose body is unknown (-1).
  t0 = clock::now();
  out.filled_depth = out.depth;
  // seen_z is the seen-free view's; the hole regions are counted for the checks.
  if (!s_.seen_free_view) out.seen_z.clear();
  out.holes = cloud::fill_holes(out.filled_depth, s_.hole_fill, &out.hole_filled, s_.seen_free_view ? &out.seen_z : nullptr,
                                s_.truth_checks);
  if (need_ids) {
    const std::uint8_t* const filled = out.hole_filled.data();
    const float *const zf = out.filled_depth.z_m.data(), *const zc = out.clean.depth.z_m.data();
    const double edge = s_.hole_fill.edge_jump_m;
    for (std::size_t i = 0; i < N; ++i)
      if (filled[i] && std::abs(zf[i] - zc[i]) <= edge) ids[i] = clean_body[i];
  }
  out.times.hole_fill = seconds_since(t0);

  // Registration, paper 000 eq. (1).
  t0 = clock::now();
  out.T_base_cam_true = camera_pose_base(m, d, renderer_.camera_id());
  cloud::MarkerSpec spec;
  spec.id = s_.marker_id;
  spec.side_m = s_.marker_side_m;
  TouchError touch{s_.touch_sigma_m, s_.touch_yaw_sigma_deg * M_PI / 180.0};
  if (!T_base_marker_measured_) T_base_marker_measured_ = measured_marker_pose_base(m, d, touch, rng);
  const Iso3 T_base_marker = *T_base_marker_measured_;
  out.marker_hidden = faults && faults->marker_hidden;
  if (out.marker_hidden && registration_) {
    // Not seen in this frame: the last good registration is held (and the frame flagged).
    out.marker_found = false;
    out.T_base_cam_est = registration_->T_base_cam;
  } else if (out.marker_hidden) {
    out.marker_found = false;
    out.T_base_cam_est = out.T_base_cam_true;
  } else if (!s_.ground_truth && registration_) {
    // The camera is registered once, as in the papers' set-up; later frames reuse it.
    out.marker_found = registration_->marker_found;
    out.T_base_cam_est = registration_->T_base_cam;
  } else {
    auto det = cloud::detect_marker(out.clean.rgb, out.K, spec);
    out.marker_found = det.has_value();
    if (det) {
      if (s_.refine_marker_with_depth) cloud::refine_marker_with_depth(*det, out.depth, out.K, spec);
      out.T_base_cam_est = cloud::register_camera(det->T_cam_marker, T_base_marker);
    } else {
      out.T_base_cam_est = out.T_base_cam_true;
    }
    registration_ = Registration{out.marker_found, out.T_base_cam_est};
  }
  if (out.marker_hidden) out.warning = "marker not visible: the registration of the last good frame is held";
  else if (!out.marker_found) out.warning = "marker not detected: the cloud is registered with the true camera pose";
  out.registration_error = cloud::pose_error(out.T_base_cam_est, out.T_base_cam_true);
  out.times.registration = seconds_since(t0);

  // Organised cloud, pass-through, median.
  t0 = clock::now();
  cloud::OrganizedCloud org, filt;
  std::string warn;
  cloud::depth_to_organized(out.filled_depth, &out.clean.rgb, out.K, org, &warn);
  if (!warn.empty()) out.warning = warn;
  out.points_valid = org.valid;
  std::vector<float> raw_range = s_.seen_free_view ? reading_ranges(org) : std::vector<float>{};
  out.times.cloud = seconds_since(t0);
  t0 = clock::now();
  cloud::WorkspaceBox box{s_.workspace_min_base_m, s_.workspace_max_base_m};
  out.removed_pass_through = cloud::pass_through(org, out.T_base_cam_est, box);
  out.removed_median = cloud::median_filter_5x5x5(org, filt, s_.median_bin_m, s_.median_min_support, s_.threads);
  out.times.filters = seconds_since(t0);

  t0 = clock::now();
  cloud::Segmentation seg = cloud::segment_by_hue(filt, seg_);
  out.labels.width = W;
  out.labels.height = H;
  out.labels.id = seg.label;
  out.times.segmentation = seconds_since(t0);

  t0 = clock::now();
  std::vector<std::size_t> pix;
  out.cloud = cloud::to_base_cloud(filt, out.T_base_cam_est, &pix);
  out.cloud.label.resize(out.cloud.size());
  std::vector<std::int32_t> true_body(out.cloud.size());
  for (std::size_t k = 0; k < pix.size(); ++k) {
    out.cloud.label[k] = seg.label[pix[k]];
    true_body[k] = out.body_id.id[pix[k]];
  }
  out.times.transform = seconds_since(t0);

  // Self-filter both ways; counts from each, the configured one applied.
  t0 = clock::now();
  const std::vector<bool>& is_arm = world.arm().is_arm_body;
  out.robot_points_true = 0;
  for (std::int32_t b : true_body)
    if (b >= 0 && static_cast<std::size_t>(b) < is_arm.size() && is_arm[b]) ++out.robot_points_true;
  out.removed_self_ids = out.removed_self_model = 0;
  // The arm's padded geometry: the model self-filter's, and the seen-free view's below.
  const std::vector<cloud::Primitive> arm = arm_primitives(m, d, is_arm, s_.self_filter_margin_m);
  const bool checks = s_.ground_truth && s_.truth_checks;
  const bool by_ids = s_.self_filter == "ids", by_model = s_.self_filter == "model";
  // The filter not applied is counted on a copy, before the applied one filters the cloud itself.
  if (checks && !by_ids) {
    cloud::PointCloud tmp = out.cloud;
    out.removed_self_ids = cloud::self_filter_ids(tmp, true_body, is_arm, nullptr);
  }
  if (checks && !by_model) {
    cloud::PointCloud tmp = out.cloud;
    out.removed_self_model = cloud::self_filter_model(tmp, arm, nullptr);
  }
  std::vector<bool> keep;
  if (by_ids) out.removed_self_ids = cloud::self_filter_ids(out.cloud, true_body, is_arm, &keep);
  else if (by_model) out.removed_self_model = cloud::self_filter_model(out.cloud, arm, &keep);
  else keep.assign(out.cloud.size(), true);
  out.robot_points_left = 0;
  std::vector<std::int32_t> body_kept;
  std::vector<std::size_t> pix_kept, pix_arm;
  for (std::size_t k = 0; k < keep.size(); ++k) {
    if (!keep[k]) {
      pix_arm.push_back(pix[k]);
      continue;
    }
    const std::int32_t b = true_body[k];
    if (b >= 0 && static_cast<std::size_t>(b) < is_arm.size() && is_arm[b]) ++out.robot_points_left;
    body_kept.push_back(b);
    pix_kept.push_back(pix[k]);
  }
  out.cloud_pixel.assign(pix_kept.begin(), pix_kept.end());
  if (s_.seen_free_view)
    out.view = make_view(out.K, out.T_base_cam_est, std::move(raw_range), filt, out.cloud, pix_kept, pix_arm,
                         s_.self_filter == "none" ? std::vector<cloud::Primitive>{} : arm,
                         out.clean.depth, s_.kinect.noise.max_range_m, out.filled_depth, out.seen_z);
  else
    out.view = cloud::DepthView{};
  out.times.self_filter = seconds_since(t0);

  // Clusters: centroids in the base frame (eq. 14) from the final cloud, names from the truth.
  out.clusters = seg.clusters;
  cloud::update_centroids(out.cloud, out.clusters);

  // Per-object IoU over the final cloud's pixels: true body vs best-overlapping cluster.
  out.objects.clear();
  if (!checks) return;
  for (const std::string& name : objects_) {
    ObjectTruth o;
    o.name = name;
    o.is_target = name.rfind("target_", 0) == 0;
    const int body = world.body_id(name);
    o.true_pos_base_m = Vec3(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
    std::vector<std::size_t> inter(out.clusters.size() + 1, 0), csize(out.clusters.size() + 1, 0);
    for (std::size_t k = 0; k < out.cloud.size(); ++k) {
      const std::int32_t l = out.cloud.label[k];
      if (l > 0) ++csize[l];
      if (body_kept[k] == body) {
        ++o.true_pixels;
        if (l > 0) ++inter[l];
      }
    }
    std::size_t best = 0;
    for (std::size_t l = 1; l < inter.size(); ++l)
      if (inter[l] > inter[best]) best = l;
    if (best > 0 && inter[best] > 0) {
      o.cluster = static_cast<int>(best) - 1;
      o.iou = static_cast<double>(inter[best]) / static_cast<double>(o.true_pixels + csize[best] - inter[best]);
      out.clusters[best - 1].name = name;
    }
    out.objects.push_back(o);
  }
}

}  // namespace pcavr::sensor
