// pcavr capture: render the work cell through the synthetic Kinect and the papers' cloud
// pipeline, and write a TUM RGB-D dataset with PCD clouds and ground truth.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <map>
#include <sstream>

#include "app/args.hpp"
#include "app/command.hpp"
#include "cloud/image_io.hpp"
#include "cloud/pcd_io.hpp"
#include "cloud/versions.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "core/json.hpp"
#include "core/tool_path.hpp"
#include "core/yaml.hpp"
#include "sensor/frame_pipeline.hpp"
#include "sim/rig.hpp"

namespace pcavr::app {
namespace {

namespace fs = std::filesystem;

std::string stamp(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", t);
  return buf;
}

// A scenario file (YAML with a `scene:` key) or an MJCF scene.
std::string scene_of(const std::string& arg) {
  const fs::path p = resolve_data_path(arg);
  const std::string ext = p.extension().string();
  if (ext == ".yaml" || ext == ".yml") {
    const YamlNode root = YamlNode::load_file(p.string());
    if (!root.is_map() || !root.has("scene")) throw InputError(p.string() + ": scenario has no 'scene' key");
    return resolve_data_path(root.at("scene").as_string()).string();
  }
  if (!fs::exists(p)) throw InputError(arg + ": scene or scenario file not found");
  return p.string();
}

std::string matrix_yaml(const Iso3& T, const char* indent) {
  std::ostringstream s;
  s.precision(9);
  for (int r = 0; r < 4; ++r) {
    s << indent << "- [";
    for (int c = 0; c < 4; ++c) s << (c ? ", " : "") << T.matrix()(r, c);
    s << "]\n";
  }
  return s.str();
}

void progress(bool tty, int done, int total) {
  if (!tty) return;
  const int width = 30, filled = total ? width * done / total : width;
  std::fprintf(stderr, "\r[%.*s%*s] %d/%d frames", filled, "##############################", width - filled, "", done, total);
  if (done == total) std::fprintf(stderr, "\n");
}

int run_capture(const std::vector<std::string>& argv) {
  const Args args(argv, {{"out", true}, {"frames", true}, {"seed", true}, {"config", true}, {"arm", true}, {"path", true}, {"no-noise", false}});
  if (args.positional().size() != 1) throw InputError("expected one scene or scenario file (see pcavr capture --help)");
  if (!args.has("out")) throw InputError("--out DIR is required");
  const long frames = args.integer("frames", 1);
  if (frames < 1 || frames > 100000) throw InputError("--frames: expected an integer in [1, 100000]");
  const long seed_l = args.integer("seed", 0);
  if (seed_l < 0) throw InputError("--seed: expected a non-negative integer");
  const auto seed = static_cast<std::uint64_t>(seed_l);

  const std::string scene = scene_of(args.positional()[0]);
  const std::string cfg_path = resolve_data_path(args.value("config", "config/sensor/kinect_v1.yaml")).string();
  sensor::PipelineSettings settings = sensor::load_pipeline_settings(cfg_path);
  if (args.flag("no-noise")) settings.kinect.noise.enabled = false;
  // The rig is loaded before anything is written, so a bad scene or arm file leaves no folder.
  sim::Rig rig(scene, resolve_data_path(args.value("arm", "config/arm.yaml")).string());
  std::unique_ptr<ToolPath> path;
  if (args.has("path")) path = std::make_unique<ToolPath>(load_tool_path_csv(resolve_data_path(args.value("path")).string()));

  // Everything goes to a sibling temporary folder, renamed into place at the end.
  const fs::path out = args.value("out");
  if (fs::exists(out) && !(fs::is_directory(out) && fs::is_empty(out)))
    throw InputError(out.string() + ": exists and is not an empty folder (choose a new --out)");
  const fs::path tmp = out.string() + ".partial-" + std::to_string(::getpid());
  fs::remove_all(tmp);
  // A failure part-way removes the temporary folder: nothing half-written is left.
  struct Cleanup {
    fs::path dir;
    bool armed = true;
    ~Cleanup() {
      std::error_code ec;
      if (armed) fs::remove_all(dir, ec);
    }
  } cleanup{tmp};
  for (const char* sub : {"rgb", "depth", "depth_clean", "labels", "clouds"}) make_output_dir(tmp / sub);

  sim::World& world = rig.world();
  world.reset();
  mj_forward(world.model(), world.data());
  sensor::FramePipeline pipeline(world, settings);
  Rng rng = make_rng(seed, 3);  // stream 3: the sensor

  std::string rgb_txt = "# color images\n# file: 'pcavr capture'\n# timestamp filename\n";
  std::string depth_txt = "# depth maps\n# file: 'pcavr capture'\n# timestamp filename\n";
  std::string assoc, gt = "# ground truth trajectory (camera optical frame in the robot base frame)\n# timestamp tx ty tz qx qy qz qw\n";
  Json jframes = Json::array();
  double sum_t = 0, sum_r = 0, max_t = 0, max_r = 0;
  std::map<std::string, double> iou_sum;
  const bool tty = ::isatty(STDERR_FILENO);
  sensor::FrameResult r;
  for (long f = 0; f < frames; ++f) {
    // Frame f at t = f / rate (stepping to the frame time, so timestamps do not drift).
    const double t_frame = static_cast<double>(f) / settings.kinect.rate_hz;
    if (t_frame > world.time_s()) sim::run_tracking(rig, path.get(), t_frame - world.time_s());
    mj_forward(world.model(), world.data());
    pipeline.process(world, rng, r);
    if (!r.warning.empty()) std::fprintf(stderr, "warning: frame %ld: %s\n", f, r.warning.c_str());
    const std::string ts = stamp(world.time_s());
    const std::string rgb_f = "rgb/" + ts + ".png", depth_f = "depth/" + ts + ".png";
    cloud::write_rgb_png((tmp / rgb_f).string(), r.clean.rgb);
    cloud::write_depth_png((tmp / depth_f).string(), r.depth);
    cloud::write_depth_png((tmp / "depth_clean" / (ts + ".png")).string(), r.clean.depth);
    cloud::write_label_png((tmp / "labels" / (ts + ".png")).string(), r.body_id);
    cloud::write_pcd((tmp / "clouds" / (ts + ".pcd")).string(), r.cloud);
    rgb_txt += ts + " " + rgb_f + "\n";
    depth_txt += ts + " " + depth_f + "\n";
    assoc += ts + " " + rgb_f + " " + ts + " " + depth_f + "\n";
    const Quat q(r.T_base_cam_true.linear());
    const Vec3& t = r.T_base_cam_true.translation();
    char line[256];
    std::snprintf(line, sizeof line, "%s %.6f %.6f %.6f %.6f %.6f %.6f %.6f\n", ts.c_str(), t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w());
    gt += line;

    Json jf = Json::object();
    jf["timestamp"] = ts;
    jf["marker_found"] = r.marker_found;
    jf["registration_error_mm"] = r.registration_error.translation_mm;
    jf["registration_error_deg"] = r.registration_error.rotation_deg;
    Json jn = Json::object();
    jn["valid_in"] = r.noise.valid_in;
    jn["out_of_range"] = r.noise.out_of_range;
    jn["edge_dropouts"] = r.noise.edge_dropouts;
    jn["grazing_dropouts"] = r.noise.grazing_dropouts;
    jn["valid_out"] = r.noise.valid_out;
    jf["noise"] = jn;
    Json jh = Json::object();  // the fill of the noisy depth's small holes (depth/ keeps them)
    jh["holes"] = r.holes.holes;
    jh["hole_px"] = r.holes.hole_px;
    jh["filled_px"] = r.holes.filled_px;
    jh["unfilled_px"] = r.holes.unfilled_px;
    jf["hole_fill"] = jh;
    jf["points_valid"] = r.points_valid;
    jf["removed_pass_through"] = r.removed_pass_through;
    jf["removed_median"] = r.removed_median;
    jf["robot_points_true"] = r.robot_points_true;
    jf["self_filter_removed_ids"] = r.removed_self_ids;
    jf["self_filter_removed_model"] = r.removed_self_model;
    jf["robot_points_left"] = r.robot_points_left;
    jf["cloud_points"] = r.cloud.size();
    Json jo = Json::object();
    for (const auto& o : r.objects) {
      jo[o.name] = o.iou;
      iou_sum[o.name] += o.iou;
    }
    jf["iou"] = jo;
    Json jc = Json::array();
    for (const auto& c : r.clusters) {
      Json cj = Json::object();
      cj["label"] = c.label;
      cj["name"] = c.name;
      cj["target"] = c.is_target;
      cj["points"] = c.points;
      cj["centroid_base_m"] = Json(Json::Array{c.centroid_m.x(), c.centroid_m.y(), c.centroid_m.z()});
      jc.push_back(cj);
    }
    jf["clusters"] = jc;
    jframes.push_back(jf);
    sum_t += r.registration_error.translation_mm;
    sum_r += r.registration_error.rotation_deg;
    max_t = std::max(max_t, r.registration_error.translation_mm);
    max_r = std::max(max_r, r.registration_error.rotation_deg);
    progress(tty, static_cast<int>(f + 1), static_cast<int>(frames));
  }
  write_file_atomic(tmp / "rgb.txt", rgb_txt);
  write_file_atomic(tmp / "depth.txt", depth_txt);
  write_file_atomic(tmp / "associations.txt", assoc);
  write_file_atomic(tmp / "groundtruth.txt", gt);

  const auto& K = pipeline.intrinsics();
  std::ostringstream cam;
  cam.precision(9);
  cam << "# Synthetic Kinect v1 of `pcavr capture`. Optical frame: x right, y down, z forward.\n"
      << "# Depth PNGs: 16-bit, 5000 per metre, 0 = no reading. labels/: MuJoCo body id + 1 (0 = background).\n"
      << "intrinsics:\n  width: " << K.width << "\n  height: " << K.height << "\n  fx_px: " << K.fx_px
      << "\n  fy_px: " << K.fy_px << "\n  cx_px: " << K.cx_px << "\n  cy_px: " << K.cy_px
      << "\n  distortion: [0, 0, 0, 0, 0]\n  depth_scale_per_m: 5000\n"
      << "extrinsics:\n  # T_base_cam (4x4, row major): p_base = T p_cam (last frame; the camera is fixed)\n  true:\n"
      << matrix_yaml(r.T_base_cam_true, "    ") << "  estimated_by_marker:\n" << matrix_yaml(r.T_base_cam_est, "    ")
      << "pipeline:\n";
  {
    std::istringstream in(config::to_yaml(settings));
    std::string l;
    while (std::getline(in, l)) cam << "  " << l << "\n";
  }
  write_file_atomic(tmp / "camera.yaml", cam.str());

  Json meta = Json::object();
  meta["scene"] = scene;
  meta["config"] = cfg_path;
  meta["seed"] = static_cast<long long>(seed);
  meta["frames"] = frames;
  meta["noise"] = settings.kinect.noise.enabled;
  Json ver = Json::object();
  ver["pcavr"] = PCAVR_VERSION;
  ver["mujoco"] = mj_versionString();
  ver["opencv"] = cloud::opencv_version();
  ver["pcl"] = cloud::pcl_version();
  meta["versions"] = ver;
  Json reg = Json::object();
  reg["mean_mm"] = sum_t / frames;
  reg["max_mm"] = max_t;
  reg["mean_deg"] = sum_r / frames;
  reg["max_deg"] = max_r;
  meta["registration_error"] = reg;
  Json iou = Json::object();
  for (const auto& [name, s] : iou_sum) iou[name] = s / frames;
  meta["mean_iou"] = iou;
  meta["frames_detail"] = jframes;
  write_file_atomic(tmp / "metadata.json", meta.dump() + "\n");

  if (fs::exists(out)) fs::remove(out);  // an empty folder
  fs::rename(tmp, out);
  cleanup.armed = false;

  std::printf("dataset        %s (%ld frame%s, TUM RGB-D layout + clouds/*.pcd)\n", out.string().c_str(), frames, frames == 1 ? "" : "s");
  std::printf("intrinsics     fx %.2f fy %.2f cx %.2f cy %.2f px (%dx%d)\n", K.fx_px, K.fy_px, K.cx_px, K.cy_px, K.width, K.height);
  std::printf("registration   mean %.2f mm %.3f deg, max %.2f mm %.3f deg (vs MuJoCo's camera)\n", sum_t / frames, sum_r / frames, max_t, max_r);
  for (const auto& [name, s] : iou_sum) std::printf("IoU            %-16s %.3f\n", name.c_str(), s / frames);
  std::printf("self-filter    last frame: robot points %zu, removed by ids %zu, by model %zu, left %zu (%s applied)\n",
              r.robot_points_true, r.removed_self_ids, r.removed_self_model, r.robot_points_left, settings.self_filter.c_str());
  std::printf("cloud          last frame: %zu points (valid %zu, pass-through -%zu, median -%zu)\n", r.cloud.size(), r.points_valid,
              r.removed_pass_through, r.removed_median);
  return 0;
}

PCAVR_COMMAND("capture", "render the synthetic Kinect and write a TUM RGB-D dataset with PCD clouds",
              "usage: pcavr capture SCENE.xml|SCENARIO.yaml --out DIR [--frames N] [--seed S]\n"
              "                     [--config FILE] [--arm FILE] [--path PATH.csv] [--no-noise]\n\n"
              "Renders the scene's Kinect headlessly (OSMesa), applies the Kinect v1 noise model and\n"
              "the papers' cloud pipeline (pass-through, 5x5x5 median, ArUco marker registration by\n"
              "paper 000 eq. (1), self-filter, hue segmentation) and writes DIR (atomically: all or\n"
              "nothing) with rgb/, depth/ (16-bit, 5000 per m), rgb.txt, depth.txt, associations.txt,\n"
              "groundtruth.txt (camera pose: timestamp tx ty tz qx qy qz qw), depth_clean/, labels/\n"
              "(true MuJoCo body id + 1), clouds/*.pcd (filtered, registered, labelled, base frame),\n"
              "camera.yaml and metadata.json (registration error, per-object IoU). Prints the\n"
              "registration error and IoU. A progress bar goes to stderr when it is a terminal.\n\n"
              "  --out DIR      output folder (must not exist, or be empty)\n"
              "  --frames N     frames at the camera rate, the arm holding its pose or following\n"
              "                 --path (default 1)\n"
              "  --seed S       seed of the sensor noise and the marker touch error (default 0)\n"
              "  --config FILE  sensor and pipeline settings (default config/sensor/kinect_v1.yaml)\n"
              "  --arm FILE     arm settings (default config/arm.yaml)\n"
              "  --path FILE    tool path CSV 't, x, y, z' for the arm during capture\n"
              "  --no-noise     clean depth (ground truth) instead of the Kinect noise model",
              run_capture);

}  // namespace
}  // namespace pcavr::app
