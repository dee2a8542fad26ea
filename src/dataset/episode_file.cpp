#include "dataset/episode_file.hpp"

#include <unistd.h>

#include <cstdio>

#include "core/error.hpp"
#include "dataset/h5.hpp"

namespace pcavr::dataset {

namespace fs = std::filesystem;

std::string demo_name(int index) { return "demo_" + std::to_string(index); }

fs::path episode_path(const fs::path& dir, int index) {
  char b[32];
  std::snprintf(b, sizeof b, "demo_%06d.hdf5", index);
  return dir / "episodes" / b;
}

std::string temporary_path(const fs::path& path) {
  std::string name(1, '.');
  name += path.filename().string();
  name += ".tmp.";
  name += std::to_string(::getpid());
  return (path.parent_path() / name).string();
}

namespace {

void write_camera(H5File& f, const std::string& g, const CameraData& c, int gzip, int cloud_gzip, H5Codec codec) {
  const std::size_t F = c.frames, H = static_cast<std::size_t>(c.height), W = static_cast<std::size_t>(c.width);
  f.group(g);
  f.attr(g, "num_frames", static_cast<long long>(F));
  f.attr(g, "width_px", static_cast<long long>(c.width));
  f.attr(g, "height_px", static_cast<long long>(c.height));
  f.attr(g, "fx_px", c.fx_px);
  f.attr(g, "fy_px", c.fy_px);
  f.attr(g, "cx_px", c.cx_px);
  f.attr(g, "cy_px", c.cy_px);
  f.attr(g, "camera_frame", std::string("optical: x right, y down, z forward along the view; pixel (u, v) centred at u, v"));
  f.attr(g, "body_names", c.body_names_json);
  const std::vector<double> K{c.fx_px, 0, c.cx_px, 0, c.fy_px, c.cy_px, 0, 0, 1};
  f.write(g + "/intrinsics_K", K, {3, 3}, 0);
  f.attr(g + "/intrinsics_K", "unit", std::string("px"));
  f.write(g + "/time_s", c.time_s, {F});
  f.attr(g + "/time_s", "unit", std::string("s"));
  f.write(g + "/tick", H5Type::kI64, c.tick.data(), {F});
  f.attr(g + "/tick", "columns", std::string("physics tick of the frame; its state is states[tick / decimation] when tick % decimation == 0"));
  f.write(g + "/rgb", H5Type::kU8, c.rgb.data(), {F, H, W, 3}, gzip, codec);
  f.attr(g + "/rgb", "unit", std::string("8-bit sRGB"));
  f.write(g + "/depth_mm", H5Type::kU16, c.depth_mm.data(), {F, H, W}, gzip, codec);
  f.attr(g + "/depth_mm", "unit", std::string("mm"));
  f.attr(g + "/depth_mm", "columns", std::string("metric depth along the optical axis: the Kinect's noisy depth with small holes "
                                                  "filled, before the pipeline's filters; 0 = no reading"));
  if (c.true_labels) {
    f.write(g + "/labels", H5Type::kI16, c.labels.data(), {F, H, W}, gzip, codec);
    f.attr(g + "/labels", "columns", std::string("MuJoCo body id seen at each pixel (-1 none); names in the group's body_names"));
  }
  f.write(g + "/T_base_cam_true", c.T_base_cam_true, {F, 4, 4});
  f.write(g + "/T_base_cam_est", c.T_base_cam_est, {F, 4, 4});
  f.attr(g + "/T_base_cam_true", "frame", std::string("camera optical frame in the base frame (MuJoCo's camera)"));
  f.attr(g + "/T_base_cam_est", "frame", std::string("camera optical frame in the base frame, registered from the marker (paper 000 eq. 1)"));
  f.attr(g + "/T_base_cam_true", "unit", std::string("m"));
  f.attr(g + "/T_base_cam_est", "unit", std::string("m"));
  f.write(g + "/marker_found", H5Type::kI8, c.marker_found.data(), {F});
  if (!c.cloud) return;
  const std::size_t P = c.cloud_pixel.size();
  f.write(g + "/cloud_points_m", H5Type::kF32, c.cloud_points_m.data(), {P, 3}, cloud_gzip, codec);
  f.attr(g + "/cloud_points_m", "frame", std::string("base (registered with T_base_cam_est)"));
  f.attr(g + "/cloud_points_m", "unit", std::string("m"));
  f.write(g + "/cloud_depth_mm", H5Type::kU16, c.cloud_depth_mm.data(), {F, H, W}, gzip, codec);
  f.attr(g + "/cloud_depth_mm", "unit", std::string("mm"));
  f.attr(g + "/cloud_depth_mm", "columns", std::string("depth along the optical axis of each cloud point at its pixel (the "
                                                        "5x5x5-median-filtered depth the cloud is built from); 0 = no point"));
  f.write(g + "/cloud_labels", H5Type::kI32, c.cloud_labels.data(), {P}, gzip, codec);
  f.attr(g + "/cloud_labels", "columns", std::string("hue segmentation cluster label (0: no object)"));
  f.write(g + "/cloud_pixel", H5Type::kU32, c.cloud_pixel.data(), {P}, gzip, codec);
  f.attr(g + "/cloud_pixel", "columns", std::string("v * width + u of each point's pixel"));
  f.write(g + "/cloud_offsets", H5Type::kI64, c.cloud_offsets.data(), {F + 1}, 0);
  f.attr(g + "/cloud_offsets", "columns", std::string("frame f's points are rows cloud_offsets[f] .. cloud_offsets[f+1]-1"));
}

void write_body(H5File& f, const DatasetSpec& spec, const EpisodeData& e) {
  const std::string g = "data/" + demo_name(e.plan.index);
  f.group("data");
  f.attr("data", "total", static_cast<long long>(e.rows));
  f.attr("data", "env_args", env_args_json(spec));
  f.attr("data", "pcavr_spec_hash", spec_hash(spec));
  f.attr("data", "pcavr_format", std::string(kFormat));
  f.group(g);
  f.attr(g, "num_samples", static_cast<long long>(e.rows));
  f.attr(g, "model_file", e.world.mjcf);
  f.attr(g, "task", e.plan.task);
  f.attr(g, "target", e.plan.target);
  f.attr(g, "environment", e.plan.environment);
  f.attr(g, "operator_profile", e.plan.profile);
  f.attr(g, "scenario", e.scenario_name);
  f.attr(g, "seed", static_cast<long long>(e.plan.seed));
  f.attr(g, "world_seed", std::to_string(e.plan.world_seed));
  f.attr(g, "world_redraws", static_cast<long long>(e.world.draw.redraws));
  f.attr(g, "world_draw", draw_json(e.world.draw).dump(0));
  f.attr(g, "success", static_cast<long long>(e.success ? 1 : 0));
  f.attr(g, "metrics", e.metrics.dump(0));
  f.attr(g, "physics_dt_s", e.dt_s);
  f.attr(g, "decimation", static_cast<long long>(e.decimation));
  f.attr(g, "control_rate_hz", 1.0 / (e.dt_s * e.decimation));
  if (e.world.draw.has_plate) {  // the press plate as simulated (replay sets it as the run did)
    f.attr(g, "plate_mass_kg", e.world.draw.plate_mass_kg);
    f.attr(g, "plate_damping_Ns_per_m", e.world.draw.plate_damping_Ns_per_m);
    f.attr(g, "plate_stiffness_N_per_m", e.world.draw.plate_stiffness_N_per_m);
  }
  f.attr(g, "goal_pos_m", Json(Json::Array{e.goal_m.x(), e.goal_m.y(), e.goal_m.z()}).dump(0));
  const std::size_t T = e.rows;
  f.write(g + "/states", e.states, {T, static_cast<std::size_t>(1 + e.nq + e.nv)});
  f.attr(g + "/states", "columns", "time_s, qpos[" + std::to_string(e.nq) + "] (rad), qvel[" + std::to_string(e.nv) + "] (rad/s)");
  f.attr(g + "/states", "unit", std::string("s, rad, rad/s"));
  f.write(g + "/actions", e.actions, {T, 6});
  f.attr(g + "/actions", "columns", "tool target x, y, z (m, base); device force x, y, z (N, base)");
  f.attr(g + "/actions", "unit", std::string("m, N"));
  f.attr(g + "/actions", "frame", std::string("base"));
  f.write(g + "/rewards", e.rewards, {T});
  f.attr(g + "/rewards", "columns", "1 while the tool centre is within the task tolerance of the goal (reach), while the contact is rendered (press), else 0");
  std::vector<std::uint8_t> dones(e.dones.begin(), e.dones.end());
  f.write(g + "/dones", H5Type::kU8, dones.data(), {T});
  f.group(g + "/obs");
  for (const Field& fl : e.obs) {
    const std::string n = g + "/obs/" + fl.name;
    if (fl.flag) {
      std::vector<std::int8_t> v(fl.data.begin(), fl.data.end());
      f.write(n, H5Type::kI8, v.data(), {T});
    } else {
      f.write(n, fl.data, fl.cols == 1 ? std::vector<std::size_t>{T} : std::vector<std::size_t>{T, static_cast<std::size_t>(fl.cols)});
    }
    f.attr(n, "unit", fl.unit);
    f.attr(n, "frame", fl.frame);
    f.attr(n, "columns", fl.columns);
  }
  f.write(g + "/collision_events", e.events, {e.events.size() / 4, 4}, 0);
  f.attr(g + "/collision_events", "columns", "start_s, end_s, peak_penetration_m, peak_normal_force_N");
  Json bodies = Json::array();
  for (const auto& b : e.event_bodies) bodies.push_back(b);
  f.attr(g + "/collision_events", "bodies", bodies.dump(0));
  if (e.has_camera) write_camera(f, g + "/camera", e.camera, spec.record.camera.gzip, spec.record.camera.cloud_gzip,
                                 spec.record.camera.compression == "lzf" ? H5Codec::kLzf : H5Codec::kGzip);
}

}  // namespace

void write_episode_file(const fs::path& path, const DatasetSpec& spec, const EpisodeData& e) {
  fs::create_directories(path.parent_path());
  const std::string tmp = temporary_path(path);
  try {
    H5File f = H5File::create(tmp);
    write_body(f, spec, e);
    f.close();
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw RuntimeError(path.string() + ": cannot move the episode file into place: " + ec.message());
}

bool episode_file_valid(const fs::path& path, const DatasetSpec& spec, int index) {
  if (!fs::exists(path)) return false;
  try {
    const H5File f = H5File::open_read(path.string());
    return f.attr_string("data", "pcavr_spec_hash") == spec_hash(spec) && f.exists("data/" + demo_name(index) + "/states");
  } catch (const std::exception&) {
    return false;
  }
}

void write_index_file(const fs::path& dir, const DatasetSpec& spec) {
  const fs::path path = dir / "dataset.hdf5";
  const std::string tmp = temporary_path(path);
  long long total = 0;
  {
    H5File f = H5File::create(tmp);
    f.group("data");
    f.attr("data", "env_args", env_args_json(spec));
    f.attr("data", "pcavr_spec_hash", spec_hash(spec));
    f.attr("data", "pcavr_format", std::string(kFormat));
    for (int i = 0; i < spec.episodes; ++i) {
      const fs::path ep = episode_path(dir, i);
      const H5File e = H5File::open_read(ep.string());
      total += static_cast<long long>(e.attr_double("data", "total"));
      f.link_external("data/" + demo_name(i), fs::relative(ep, dir).string(), "data/" + demo_name(i));
    }
    f.attr("data", "total", total);
    f.close();
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw RuntimeError(path.string() + ": cannot move the index file into place: " + ec.message());
}

}  // namespace pcavr::dataset
