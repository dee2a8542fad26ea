#include "dataset/spec.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <random>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/json.hpp"
#include "core/rng.hpp"
#include "core/yaml.hpp"

namespace pcavr::dataset {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail_at(const YamlNode& root, const std::string& file, const std::vector<std::string>& path,
                          const std::string& what) {
  YamlNode n = root;
  std::string keys;
  bool found = true;
  for (const auto& k : path) {
    keys += (keys.empty() ? "" : ".") + k;
    if (found && n.is_map() && n.has(k)) n = n.at(k);
    else found = false;
  }
  if (found) n.fail(what);
  throw InputError(file + ": " + keys + ": " + what);
}

// The contact cell's plate (0.15, -0.35, half side 0.05) stays on the table (edges at x 0.45,
// y -0.75) and within the arm's reach when moved by up to this much on each axis.
constexpr double kMaxPlateOffset_m = 0.2;

void check_interval(const YamlNode& root, const std::string& file, const std::string& key, const Interval& r) {
  if (!(r.min <= r.max))
    fail_at(root, file, {"randomize", key}, "expected min <= max, got min " + format_double(r.min) + " > max " + format_double(r.max));
}

void validate(const DatasetSpec& s, const YamlNode& root) {
  if (!s.tasks.reach && !s.tasks.free && !s.tasks.press) fail_at(root, s.file, {"tasks"}, "expected reach, free and/or press");
  if (s.tasks.reach && s.tasks.reach->targets.empty()) fail_at(root, s.file, {"tasks", "reach", "targets"}, "expected at least one target");
  if (s.tasks.free)
    for (int i = 0; i < 3; ++i)
      if (!(s.tasks.free->box_min_m[i] < s.tasks.free->box_max_m[i]))
        fail_at(root, s.file, {"tasks", "free"}, "expected box_min_m < box_max_m on every axis");
  if ((s.record.camera.tum || s.record.camera.preview_mp4) && !s.record.camera.enabled)
    fail_at(root, s.file, {"record", "camera", "enabled"}, "the TUM layout and MP4 previews need the camera: set record.camera.enabled: true");
  if (s.environments.empty()) fail_at(root, s.file, {"environments"}, "at least one environment is required");
  if (s.operators.profiles.empty()) fail_at(root, s.file, {"operators", "profiles"}, "expected at least one profile");
  for (const auto& p : s.operators.profiles)
    if (p != "experienced" && p != "novice") fail_at(root, s.file, {"operators", "profiles"}, "'" + p + "' is not one of: experienced, novice");
  if (!s.operators.replay_dir.empty()) {
    const fs::path d = resolve_data_path(s.operators.replay_dir);
    if (!fs::is_directory(d)) fail_at(root, s.file, {"operators", "replay_dir"}, "'" + s.operators.replay_dir + "' is not a directory");
    bool any = false;
    for (const auto& e : fs::directory_iterator(d)) any = any || e.path().extension() == ".csv";
    if (!any) fail_at(root, s.file, {"operators", "replay_dir"}, "'" + s.operators.replay_dir + "' holds no .csv files");
  }
  const Randomization& r = s.randomize;
  const std::pair<const char*, const Interval*> ranges[] = {
      {"obstacle_count", &r.obstacle_count}, {"obstacle_offset_m", &r.obstacle_offset_m}, {"obstacle_yaw_rad", &r.obstacle_yaw_rad},
      {"obstacle_size_scale", &r.obstacle_size_scale}, {"hue_jitter_deg", &r.hue_jitter_deg}, {"saturation", &r.saturation},
      {"value", &r.value}, {"target_offset_m", &r.target_offset_m}, {"table_saturation", &r.table_saturation},
      {"table_value", &r.table_value}, {"table_hue_deg", &r.table_hue_deg}, {"light_offset_m", &r.light_offset_m},
      {"light_diffuse", &r.light_diffuse}, {"camera_offset_m", &r.camera_offset_m}, {"camera_rot_rad", &r.camera_rot_rad}, {"start_offset_m", &r.start_offset_m},
      {"kinect_noise_scale", &r.kinect_noise_scale}, {"table_texture_contrast", &r.table_texture_contrast},
      {"plate_mass_kg", &r.plate_mass_kg}, {"plate_damping_Ns_per_m", &r.plate_damping_Ns_per_m},
      {"plate_stiffness_N_per_m", &r.plate_stiffness_N_per_m}, {"plate_offset_m", &r.plate_offset_m}};
  for (const auto& [key, iv] : ranges) check_interval(root, s.file, key, *iv);
  if (r.obstacle_count.min < 0 || r.obstacle_count.max > 3)
    fail_at(root, s.file, {"randomize", "obstacle_count"}, "expected 0 <= min <= max <= 3 (red, green, blue)");
  if (r.obstacle_size_scale.min <= 0) fail_at(root, s.file, {"randomize", "obstacle_size_scale"}, "expected min > 0");
  if (std::abs(r.hue_jitter_deg.min) > 30 || std::abs(r.hue_jitter_deg.max) > 30)
    fail_at(root, s.file, {"randomize", "hue_jitter_deg"}, "expected within [-30, 30] deg (the hue classes stay apart)");
  for (const char* k : {"saturation", "value", "table_saturation", "table_value", "light_diffuse"}) {
    const Interval* iv = nullptr;
    for (const auto& [key, p] : ranges)
      if (std::string(key) == k) iv = p;
    if (iv->min < 0 || iv->max > 1) fail_at(root, s.file, {"randomize", k}, "expected within [0, 1]");
  }
  if (r.plate_mass_kg.min <= 0) fail_at(root, s.file, {"randomize", "plate_mass_kg"}, "expected min > 0");
  if (r.plate_damping_Ns_per_m.min < 0) fail_at(root, s.file, {"randomize", "plate_damping_Ns_per_m"}, "expected min >= 0");
  if (r.plate_stiffness_N_per_m.min <= 0) fail_at(root, s.file, {"randomize", "plate_stiffness_N_per_m"}, "expected min > 0");
  if (std::abs(r.plate_offset_m.min) > kMaxPlateOffset_m || std::abs(r.plate_offset_m.max) > kMaxPlateOffset_m)
    fail_at(root, s.file, {"randomize", "plate_offset_m"},
            "expected within [-" + format_double(kMaxPlateOffset_m) + ", " + format_double(kMaxPlateOffset_m) + "] m (the plate stays on the table, in reach)");
  if (r.table_saturation.max > 0.35)
    fail_at(root, s.file, {"randomize", "table_saturation"}, "expected max <= 0.35 (a saturated table would join a hue class)");
}

DatasetSpec spec_from(const YamlNode& node, const std::string& file, const std::string& text) {
  if (!node.is_map()) node.fail("expected a dataset spec mapping");
  DatasetSpec s;
  s.file = file;
  s.text = text;
  config::load_into(node, s);
  validate(s, node);
  return s;
}

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::vector<std::string> replay_files(const DatasetSpec& s) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(resolve_data_path(s.operators.replay_dir)))
    if (e.path().extension() == ".csv") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

std::string fmt(double x) { return format_double(std::round(x * 1e4) / 1e4); }

std::string free_tour(const FreeTasks& f, std::uint64_t seed) {
  Rng rng = make_rng(seed, 0xF7EEu);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::string pts = "[";
  for (int i = 0; i < f.waypoints; ++i) {
    Vec3 p;
    for (int a = 0; a < 3; ++a) p[a] = f.box_min_m[a] + u(rng) * (f.box_max_m[a] - f.box_min_m[a]);
    pts += std::string(i ? "," : "") + "[" + fmt(p.x()) + "," + fmt(p.y()) + "," + fmt(p.z()) + "]";
  }
  return pts + "]";
}

}  // namespace

DatasetSpec parse_dataset_spec(const std::string& text, const std::string& name) {
  return spec_from(YamlNode::parse(text, name), name, text);
}

DatasetSpec load_dataset_spec(const std::string& path, const std::vector<std::string>& overrides) {
  YamlNode doc = YamlNode::load_file(path);
  if (!doc.is_map()) doc.fail("expected a dataset spec mapping");
  YAML::Node root = doc.raw();
  for (const auto& o : overrides) apply_override(root, o);
  YAML::Emitter out;
  out << root;
  return spec_from(YamlNode(root, path, ""), path, std::string(out.c_str()) + "\n");
}

std::string spec_hash(const DatasetSpec& spec) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(spec.text)));
  return buf;
}

EpisodePlan plan_episode(const DatasetSpec& s, int index) {
  // The (task, target) slots, then environments, then profiles: episode i takes slot i mod n.
  std::vector<std::pair<std::string, std::string>> tasks;
  if (s.tasks.reach)
    for (const auto& t : s.tasks.reach->targets) tasks.emplace_back("reach", t);
  if (s.tasks.free) tasks.emplace_back("free", "");
  if (s.tasks.press) tasks.emplace_back("press", "plate");
  const std::size_t nt = tasks.size(), ne = s.environments.size(), np = s.operators.profiles.size();
  const std::size_t i = static_cast<std::size_t>(index);
  EpisodePlan p;
  p.index = index;
  p.task = tasks[i % nt].first;
  p.target = tasks[i % nt].second;
  p.scenario = p.task == "press" ? s.tasks.press->scenario : s.scenario;
  const DatasetEnvironment& env = s.environments[(i / nt) % ne];
  p.environment = env.name;
  p.profile = s.operators.profiles[(i / (nt * ne)) % np];
  p.seed = static_cast<int>(mix_seed(s.seed, 2000u + i) % 2147483647ull);
  p.world_seed = mix_seed(s.seed, 0x5EED0000ull + i);

  std::vector<std::string>& o = p.overrides;
  o = s.set.items;
  o.insert(o.end(), env.overrides.items.begin(), env.overrides.items.end());
  o.push_back("seed=" + std::to_string(p.seed));
  if (p.task == "reach") {
    o.push_back("task.kind=reach");
    o.push_back("task.target=" + p.target);
    o.push_back("duration_s=" + format_double(s.tasks.reach->duration_s));
    o.push_back("stop_when_done=true");
  } else if (p.task == "press") {
    o.push_back("task.kind=press");
    o.push_back("duration_s=" + format_double(s.tasks.press->duration_s));
    o.push_back("stop_when_done=false");
  } else {
    const FreeTasks& f = *s.tasks.free;
    o.push_back("task.kind=free");
    o.push_back("duration_s=" + format_double(f.duration_s));
    o.push_back("stop_when_done=false");
  }
  if (!s.operators.replay_dir.empty()) {
    const auto files = replay_files(s);
    p.profile = "replay";
    p.replay_file = files[i % files.size()];
    o.push_back("operator.kind=replay");
    o.push_back("operator.frame=world");
    o.push_back("operator.path_file=" + p.replay_file);
  } else if (p.task == "free") {
    const FreeTasks& f = *s.tasks.free;
    p.profile = "scripted";
    o.push_back("operator.kind=scripted");
    o.push_back("operator.frame=world");
    o.push_back("operator.speed_m_per_s=" + format_double(f.speed_m_per_s));
    o.push_back("operator.waypoints_m=" + free_tour(f, p.world_seed));
  } else {
    o.push_back("operator.kind=simulated");
    o.push_back("operator.profile=" + p.profile);
  }
  return p;
}

}  // namespace pcavr::dataset
