// pcavr probe: run the constraint engine alone over a PCD cloud along a HIP path.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "app/args.hpp"
#include "app/command.hpp"
#include "cloud/hole_fill.hpp"
#include "cloud/pcd_io.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "core/json.hpp"
#include "core/tool_path.hpp"
#include "haptics/engine.hpp"
#include "operator/device.hpp"

namespace pcavr::app {
namespace {

Vec3 parse_vec3(const std::string& text, const std::string& what) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(x)) throw InputError(what + ": expected x,y,z in metres, got '" + text + "'");
    v.push_back(x);
  }
  if (v.size() != 3) throw InputError(what + ": expected x,y,z in metres, got '" + text + "'");
  return Vec3(v[0], v[1], v[2]);
}

// Which forbidden regions were applied, and why the depth map was not.
std::string seen_free_summary(const haptics::ConstraintModel& model, const std::string& no_view) {
  const haptics::SeenFreeSpace& u = model.unseen();
  const auto mode = model.settings().regional.seen_free_space.mode;
  std::string s = u.uses_depth_map() ? "points + depth map" : "points";
  if (u.uses_support()) s += " + support columns";
  const bool wanted = mode == haptics::SeenFreeMode::kDepthMap || mode == haptics::SeenFreeMode::kBoth;
  if (wanted && !u.uses_depth_map()) s += " (no depth map: " + no_view + ")";
  return s;
}

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

int run_probe(const std::vector<std::string>& argv) {
  const Args args(argv, {{"path", true}, {"out", true}, {"config", true}, {"target", true}, {"target-label", true, true},
                         {"device", true}});
  if (args.positional().size() != 1) throw InputError("expected one PCD cloud (see pcavr probe --help)");
  if (!args.has("path")) throw InputError("--path HIP.csv is required");
  if (!args.has("out")) throw InputError("--out DIR is required");
  const std::string cloud_file = resolve_data_path(args.positional()[0]).string();
  const std::string path_file = resolve_data_path(args.value("path")).string();
  const std::string config_file = resolve_data_path(args.value("config", "config/haptics.yaml")).string();

  // Everything is read and checked before anything is written.
  const haptics::HapticsSettings settings = haptics::load_haptics_settings(config_file);
  const op::DeviceSpec device = op::device_preset(args.value("device", "geomagic_touch"));
  std::size_t dropped = 0;
  cloud::PcdGrid grid;
  cloud::PointCloud cloud = cloud::read_pcd(cloud_file, &dropped, &grid);
  const ToolPath path = load_tool_path_csv(path_file);  // HIP path, cloud frame
  haptics::ConstraintModel model(settings, config_file);
  std::vector<std::int32_t> target_labels;
  for (const auto& s : args.values("target-label")) {
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0') throw InputError("--target-label: expected an integer label, got '" + s + "'");
    target_labels.push_back(static_cast<std::int32_t>(v));
  }
  if (!target_labels.empty() && !cloud.has_labels()) throw InputError("--target-label: " + cloud_file + " has no label field");
  model.set_target_labels(target_labels);
  if (args.has("target")) model.set_target(parse_vec3(args.value("target"), "--target"));
  const std::filesystem::path out_dir = args.value("out");

  // An organised capture gives the seen free space too (its VIEWPOINT is the camera); an
  // unorganised cloud, or one that is no pinhole projection of its grid, the points alone.
  std::string no_view = "the cloud is not organised (HEIGHT 1)";
  std::optional<cloud::DepthView> view;
  if (grid.width > 0) view = cloud::view_from_organized(grid.width, grid.height, grid.p_m, grid.label, grid.T_cloud_sensor, &no_view);
  // An organised capture whose sensor is at the origin is in the camera's own frame (z forward,
  // no "down" for the support columns).
  if (view && grid.T_cloud_sensor.isApprox(Eigen::Isometry3d::Identity())) cloud.frame = "camera";
  // Its small holes are filled first, from their farther side, as the camera pipeline does.
  const std::size_t filled = view ? cloud::fill_view_holes(*view, cloud, cloud::HoleFillSettings{}) : 0;
  const auto b0 = std::chrono::steady_clock::now();
  model.update_cloud(cloud, {}, view ? &*view : nullptr);
  const double build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - b0).count();

  const double dt = settings.tick_s;
  const long ticks = static_cast<long>(std::floor((path.t_s.back() - path.t_s.front()) / dt + 1e-9)) + 1;
  if (ticks > 100'000'000) throw InputError(path_file + ": path too long for tick_s = " + format_double(dt));
  haptics::ConstraintState state;
  op::DeviceState device_state;
  haptics::TickOutput out;
  std::vector<double> tick_us;
  tick_us.reserve(static_cast<std::size_t>(ticks));
  std::string csv =
      "t,hip_x,hip_y,hip_z,proxy_x,proxy_y,proxy_z,f_regional_x,f_regional_y,f_regional_z,"
      "f_attractive_x,f_attractive_y,f_attractive_z,f_repulsive_x,f_repulsive_y,f_repulsive_z,"
      "f_total_x,f_total_y,f_total_z\n";
  const double r_tool = settings.regional.tool_radius_m;
  double max_pen = 0, max_force = 0, jitter_sq = 0, max_behind = -1e300;
  Vec3 prev_f = Vec3::Zero();
  for (long k = 0; k < ticks; ++k) {
    const double t = path.t_s.front() + k * dt;
    const Vec3 hip = path.at(t);
    const auto t0 = std::chrono::steady_clock::now();
    haptics::tick(model, state, hip, out);
    out.f_device_N = op::renderable_force(device, device_state, out.f_device_N, dt);  // what the device renders
    tick_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    const double d = haptics::nearest_distance(model.index(), model.forbidden_mask(), out.proxy_m, r_tool);
    max_pen = std::max(max_pen, r_tool - std::min(d, r_tool));
    if (view) max_behind = std::max(max_behind, haptics::behind_measured_m(*view, out.proxy_m));
    max_force = std::max(max_force, out.f_device_N.norm());
    if (k > 0) jitter_sq += (out.f_device_N - prev_f).squaredNorm();
    prev_f = out.f_device_N;
    const Vec3* cols[] = {&hip, &out.proxy_m, &out.f_regional_N, &out.f_attractive_N, &out.f_repulsive_N, &out.f_device_N};
    csv += fmt(t);
    for (const Vec3* v : cols)
      for (int i = 0; i < 3; ++i) (csv += ',') += fmt((*v)[i]);
    csv += '\n';
  }
  std::vector<double> sorted = tick_us;
  std::sort(sorted.begin(), sorted.end());

  Json summary = Json::object();
  summary["cloud"] = cloud_file;
  summary["points"] = cloud.size();
  summary["dropped_nan_points"] = dropped;
  summary["frame"] = cloud.frame;
  summary["config"] = config_file;
  summary["backend"] = settings.index.backend;
  summary["guidance"] = std::string(config::name_of(settings.guidance.method));
  summary["obstacle_clusters"] = model.obstacle_count();
  if (model.has_target()) summary["target_m"] = Json(Json::Array{model.target_m().x(), model.target_m().y(), model.target_m().z()});
  summary["ticks"] = ticks;
  summary["tick_s"] = dt;
  summary["contact_ticks"] = state.contact_ticks;
  summary["depenetrations"] = state.depenetrations;
  summary["max_penetration_m"] = max_pen;
  summary["seen_free_space"] = seen_free_summary(model, view ? "" : no_view);
  if (view) summary["hole_pixels_filled"] = filled;
  // How far the proxy (the tool centre) ever went behind the surface the camera measured along
  // its own ray (m; negative: it stayed that far in front of it). Organised captures only.
  if (view) summary["max_behind_measured_m"] = max_behind;
  summary["max_force_N"] = max_force;
  // RMS of the tick-to-tick change of the commanded force (N): 0 for a constant force.
  summary["force_jitter_N"] = ticks > 1 ? std::sqrt(jitter_sq / static_cast<double>(ticks - 1)) : 0.0;
  Json timing = Json::object();
  timing["index_build_ms"] = build_ms;
  timing["tick_median_us"] = sorted[sorted.size() / 2];
  timing["tick_p99_us"] = sorted[std::min(sorted.size() - 1, sorted.size() * 99 / 100)];
  timing["tick_max_us"] = sorted.back();
  summary["timing"] = timing;

  make_output_dir(out_dir);
  write_file_atomic(out_dir / "probe.csv", csv);
  write_file_atomic(out_dir / "summary.json", summary.dump() + "\n");
  std::printf("probe          %ld ticks over %zu points (%s back-end, %s guidance)\n", ticks, cloud.size(),
              settings.index.backend.c_str(), std::string(config::name_of(settings.guidance.method)).c_str());
  std::printf("penetration    max %.3f mm of the %.1f mm tool sphere into the cloud\n", 1e3 * max_pen, 1e3 * r_tool);
  std::printf("forbidden      %s\n", seen_free_summary(model, view ? "" : no_view).c_str());
  if (view) std::printf("behind         the proxy went at most %.2f mm behind the measured surface along its ray\n", 1e3 * max_behind);
  std::printf("force          max %.3f N, jitter %.4f N rms per tick\n", max_force, ticks > 1 ? std::sqrt(jitter_sq / (ticks - 1)) : 0.0);
  std::printf("timing         index build %.2f ms, tick median %.2f us, p99 %.2f us\n", build_ms, sorted[sorted.size() / 2],
              sorted[std::min(sorted.size() - 1, sorted.size() * 99 / 100)]);
  std::printf("wrote          %s, %s\n", (out_dir / "probe.csv").string().c_str(), (out_dir / "summary.json").string().c_str());
  return 0;
}

PCAVR_COMMAND("probe", "run the haptic constraint engine over a PCD cloud along a HIP path",
              "usage: pcavr probe CLOUD.pcd --path HIP.csv --out DIR [--config FILE] [--target x,y,z]\n"
              "                  [--target-label N]... [--device NAME]\n\n"
              "Runs the regional constraint (non-tunnelling proxy for the spherical tool) and the\n"
              "guidance constraint (LAFF or robot-centred PFF) at every haptic tick along the HIP path,\n"
              "in the cloud's own frame, and writes DIR/probe.csv (per tick: t, HIP, proxy, regional,\n"
              "attractive, repulsive and total device force, SI units) and DIR/summary.json (ticks, max\n"
              "penetration of the tool sphere into the cloud's points, max force, force jitter, index\n"
              "build time, tick median and p99, which forbidden regions applied). An organised PCD is a\n"
              "camera's capture: its VIEWPOINT header is the camera's pose, and the space it did not see\n"
              "to be free (behind the measured surface, along rays without a reading) is forbidden too\n"
              "(regional.seen_free_space), after its small holes are filled from their farther side (the\n"
              "camera pipeline's hole filling); summary.json then says how many pixels were filled and how\n"
              "far the proxy ever went behind the measured surface along its ray.\n\n"
              "  --path FILE        HIP path: rows 't, x, y, z' (s, m), linearly interpolated per tick\n"
              "  --out DIR          output folder (created; files are written atomically)\n"
              "  --config FILE      constraint parameters (default config/haptics.yaml;\n"
              "                     config/haptics_paper.yaml holds the papers' literal values)\n"
              "  --target x,y,z     attractive pole (m); default: centroid of the --target-label points\n"
              "  --target-label N   points with PCD label N are the target (repeatable); with a label\n"
              "                     field, label 0 is the table (forbidden, no obstacle) and every other\n"
              "                     label one obstacle cluster; without one, every point is an obstacle\n"
              "  --device NAME      haptic device whose peak and continuous ratings limit the total force\n"
              "                     (geomagic_touch, the default, or phantom_desktop)",
              run_probe);

}  // namespace
}  // namespace pcavr::app
