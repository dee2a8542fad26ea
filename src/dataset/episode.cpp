#include "dataset/episode.hpp"

#include <algorithm>
#include <iterator>
#include <optional>
#include <chrono>
#include <memory>
#include <filesystem>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/yaml.hpp"
#include "dataset/contact_force.hpp"
#include "dataset/model_dir.hpp"
#include "sensor/kinect_settings.hpp"
#include "sim/ft_sensor.hpp"
#include "teleop/loop.hpp"
#include "teleop/outputs.hpp"

namespace pcavr::dataset {

namespace {

namespace fs = std::filesystem;

Field field(const std::string& name, const std::string& unit, const std::string& frame, const std::string& columns, int cols,
            bool flag = false) {
  return Field{name, unit, frame, columns, cols, flag, {}};
}

void push(Field& f, const Vec3& v) { f.data.insert(f.data.end(), {v.x(), v.y(), v.z()}); }

// The Kinect's noise scaled for this episode, as a settings file beside the world.
std::string scaled_kinect_config(const std::string& base, double scale, const fs::path& dir) {
  const std::string path = resolve_data_path(base).string();
  YAML::Node n = YamlNode::load_file(path).raw();
  if (!n.IsMap()) throw InputError(path + ": expected a mapping of pipeline settings");
  const sensor::KinectNoiseSettings def;
  YAML::Node noise = n["kinect"]["noise"];
  const double a = noise["sigma_a_m"] ? noise["sigma_a_m"].as<double>() : def.sigma_a_m;
  const double b = noise["sigma_b_per_m"] ? noise["sigma_b_per_m"].as<double>() : def.sigma_b_per_m;
  noise["sigma_a_m"] = a * scale;
  noise["sigma_b_per_m"] = b * scale;
  YAML::Emitter out;
  out << n;
  const fs::path file = dir / "kinect.yaml";
  write_file_atomic(file, std::string(out.c_str()) + "\n");
  return file.string();
}

// A press task's row (paper 001): affRLS's estimate and forgetting factor, the contact forces,
// the estimator's and the renderer's state (teleop::ContactSignals).
std::vector<Field> press_fields() {
  const char* axis = "along the press axis (base z), pressing positive";
  return {field("press_mass_hat_kg", "kg", "-", "affRLS's m (paper 001 eq. 14)", 1),
          field("press_damping_hat_Ns_per_m", "N s/m", "-", "affRLS's b (paper 001 eq. 14)", 1),
          field("press_stiffness_hat_N_per_m", "N/m", "-", "affRLS's k (paper 001 eq. 14)", 1),
          field("press_forgetting_factor", "1", "-", "affRLS's lambda (paper 001 eq. 18 and its algorithm)", 1),
          field("press_force_true_N", "N", "base", std::string("exact tool-plate contact force (MuJoCo), ") + axis, 1),
          field("press_force_measured_N", "N", "base", std::string("conditioned wrist F/T force given to affRLS (0 out of contact), ") + axis, 1),
          field("press_force_rendered_N", "N", "base",
                std::string("contact force rendered to the operator before the device scale (press.force_scale), ") + axis, 1),
          field("press_touching", "1", "-", "the slave's onset detector holds contact", 1, true),
          field("press_estimating", "1", "-", "the conditioned force is above release: affRLS updates", 1, true),
          field("press_rendering", "1", "-", "the master renders the contact in place of the constraints' force", 1, true)};
}

void record_press(std::vector<Field>& f, std::size_t first, const teleop::ContactSignals& c) {
  const double v[] = {c.theta_hat.x(), c.theta_hat.y(), c.theta_hat.z(), c.lambda,    c.f_true_N,
                      c.f_measured_N,  c.f_rendered_N,  c.touching ? 1.0 : 0.0, c.in_contact ? 1.0 : 0.0, c.rendering ? 1.0 : 0.0};
  for (std::size_t k = 0; k < std::size(v); ++k) f[first + k].data.push_back(v[k]);
}

struct Recorder {
  std::vector<Field> f;
  Recorder() {
    f = {field("joint_pos_rad", "rad", "joint", "arm_1_joint .. arm_7_joint", 7),
         field("joint_vel_rad_per_s", "rad/s", "joint", "arm_1_joint .. arm_7_joint", 7),
         field("joint_torque_Nm", "N m", "joint", "arm_1_motor .. arm_7_motor (applied control)", 7),
         field("tool_pos_m", "m", "base", "x, y, z of the tool centre point (site tcp)", 3),
         field("tool_quat_wxyz", "1", "base", "w, x, y, z of the tool frame", 4),
         field("hip_pos_m", "m", "base", "x, y, z of the haptic interaction point", 3),
         field("proxy_pos_m", "m", "base", "x, y, z of the proxy (virtual robot)", 3),
         field("force_regional_N", "N", "base", "x, y, z", 3),
         field("force_attractive_N", "N", "base", "x, y, z", 3),
         field("force_repulsive_N", "N", "base", "x, y, z", 3),
         field("force_device_N", "N", "base", "x, y, z of what the device rendered", 3),
         field("wrist_force_N", "N", "sensor", "x, y, z at ft_site (arm side on probe side)", 3),
         field("wrist_torque_Nm", "N m", "sensor", "x, y, z at ft_site", 3),
         field("contact_force_N", "N", "base", "x, y, z: sum of the environment's contact forces on the arm", 3),
         field("proxy_in_contact", "1", "-", "the constraint engine holds the proxy on a surface", 1, true),
         field("arm_in_contact", "1", "-", "any arm link touches the environment (MuJoCo contact)", 1, true),
         field("collision", "1", "-", "the arm touches the environment, the task's target excluded", 1, true)};
  }
  std::size_t press_first = 0;  // index of the first press field (press tasks)
  void add_press() {
    press_first = f.size();
    for (auto& p : press_fields()) f.push_back(std::move(p));
  }
  Field& operator[](std::size_t i) { return f[i]; }
};

// One control-rate row, after its tick's step: kinematics, contacts, sensors and controls in the
// world are those of the row's state (`state_row`, taken before the step).
void record_row(EpisodeData& e, Recorder& rec, const std::vector<double>& state_row, const teleop::LoopState& s,
                const teleop::Scenario& sc) {
  const sim::World& world = s.slave.rig->world();
  const mjData* d = world.data();
  e.states.insert(e.states.end(), state_row.begin(), state_row.end());
  for (int j = 0; j < sim::kArmDof; ++j) {
    rec[0].data.push_back(state_row[1 + static_cast<std::size_t>(world.arm().qpos_adr[j])]);
    rec[1].data.push_back(state_row[1 + static_cast<std::size_t>(e.nq + world.arm().dof_adr[j])]);
    rec[2].data.push_back(d->ctrl[world.arm().actuator[j]]);
  }
  const ToolPose pose = tool_pose(world);
  push(rec[3], pose.pos_m);
  rec[4].data.insert(rec[4].data.end(), {pose.quat_wxyz.w(), pose.quat_wxyz.x(), pose.quat_wxyz.y(), pose.quat_wxyz.z()});
  const teleop::TickRecord& t = s.last;
  push(rec[5], t.hip_m);
  push(rec[6], t.proxy_m);
  push(rec[7], t.f_regional_N);
  push(rec[8], t.f_attractive_N);
  push(rec[9], t.f_repulsive_N);
  push(rec[10], t.f_device_N);
  const sim::Wrench w = sim::wrist_wrench_sensor(world);
  push(rec[11], w.force_N);
  push(rec[12], w.torque_Nm);
  const Vec3 fc = total_arm_contact_force_N(world);
  push(rec[13], fc);
  rec[14].data.push_back(t.in_contact ? 1 : 0);
  rec[15].data.push_back(s.slave.rig->contacts().in_contact() ? 1 : 0);
  rec[16].data.push_back(t.collision ? 1 : 0);
  const Vec3 target = s.slave.rig->controller().target_m();
  e.actions.insert(e.actions.end(), {target.x(), target.y(), target.z(), t.f_device_N.x(), t.f_device_N.y(), t.f_device_N.z()});
  const std::optional<teleop::ContactSignals> press = s.task->contact_signals();
  if (press) record_press(rec.f, rec.press_first, *press);
  // Reward: the task's success condition this row (reach: the tool within tolerance of the goal;
  // press: the contact rendered; free: none).
  bool near = sc.task.kind == teleop::TaskKind::kReach && (t.ree_m - e.goal_m).norm() <= sc.task.tolerance_m;
  if (sc.task.kind == teleop::TaskKind::kPress) near = press && press->rendering;
  e.rewards.push_back(near ? 1 : 0);
  e.dones.push_back(0);
  ++e.rows;
}

// The episode's metrics and events from the finished loop.
void finish_episode(EpisodeData& e, const teleop::RunResult& r, const teleop::Scenario& sc) {
  for (const auto& ev : r.events) {
    e.events.insert(e.events.end(), {ev.start_s, ev.end_s, ev.peak_penetration_m, ev.peak_normal_force_N});
    e.event_bodies.push_back(ev.env_body);
  }
  e.success = sc.task.kind == teleop::TaskKind::kFree ? r.metrics.collisions == 0 : r.metrics.reached;  // press: the contact rendered for the dwell
  Json mj = Json::object();
  for (const auto& [k, v] : teleop::metric_values(r.metrics))
    if (k != "missed_deadlines") mj[k] = v;  // wall-clock dependent
  e.metrics = mj;
}

}  // namespace

std::string env_args_json(const DatasetSpec& spec) {
  Json j = Json::object();
  j["env_name"] = "pcavr_workcell";
  j["type"] = 0;  // not one of robomimic's EnvType values: pcavr environments are not robosuite ones
  Json k = Json::object();
  k["simulator"] = "MuJoCo";
  k["scenario"] = spec.scenario;
  k["control_freq_hz"] = 1000.0 / spec.record.decimation;
  k["physics_dt_s"] = 0.001;
  k["decimation"] = spec.record.decimation;
  k["robot"] = "Schunk LWA 4D";
  k["frames"] = "base: the robot base frame (MuJoCo's world frame); sensor: ft_site; joint: per joint";
  k["units"] = "SI: m, rad, s, N, N m";
  j["env_kwargs"] = k;
  return j.dump(0);
}

namespace {

teleop::Scenario episode_scenario(const DatasetSpec& spec, const EpisodePlan& plan) {
  const fs::path base = resolve_data_path(plan.scenario);
  if (!fs::exists(base))
    throw InputError(spec.file + (plan.task == "press" ? ": tasks.press.scenario: '" : ": scenario: '") + plan.scenario + "' not found");
  try {
    return teleop::load_scenario(base.string(), plan.overrides);
  } catch (const InputError& err) {
    throw InputError(spec.file + ": episode " + std::to_string(plan.index) + " (" + plan.task + " " + plan.target + ", environment " +
                     plan.environment + "): " + err.what());
  }
}

}  // namespace

void check_episode_inputs(const DatasetSpec& spec) {
  // Every (task, environment, profile) slot appears within the first T * E * P episodes.
  const int slots = static_cast<int>(((spec.tasks.reach ? spec.tasks.reach->targets.size() : 0) + (spec.tasks.free ? 1 : 0) +
                                      (spec.tasks.press ? 1 : 0)) *
                                     spec.environments.size() * spec.operators.profiles.size());
  std::vector<std::string> scenes;
  for (int i = 0; i < std::min(spec.episodes, slots); ++i) {
    const teleop::Scenario sc = episode_scenario(spec, plan_episode(spec, i));
    const std::string scene = resolve_data_path(sc.scene).string();
    if (std::find(scenes.begin(), scenes.end(), scene) != scenes.end()) continue;
    scenes.push_back(scene);
    try {
      nominal_world(scene);
    } catch (const InputError& err) {
      throw InputError(spec.file + ": scenario " + plan_episode(spec, i).scenario + ": " + err.what());
    }
  }
}

EpisodeData run_episode(const DatasetSpec& spec, int index, const std::string& work_dir) {
  const auto wall0 = std::chrono::steady_clock::now();
  EpisodeData e;
  e.plan = plan_episode(spec, index);
  e.decimation = spec.record.decimation;
  teleop::Scenario sc = episode_scenario(spec, e.plan);
  e.scenario_name = sc.name;
  const std::string scene = resolve_data_path(sc.scene).string();
  e.world = generate_world(spec, scene, e.plan.world_seed, work_dir + "_check");
  if (e.world.draw.has_plate && sc.task.kind == teleop::TaskKind::kPress) {
    // The plate the run simulates is the world's: drawn, or (not randomised) the scenario's.
    if (spec.randomize.enabled) {
      sc.press.plate = {e.world.draw.plate_mass_kg, e.world.draw.plate_damping_Ns_per_m, e.world.draw.plate_stiffness_N_per_m};
    } else {
      e.world.draw.plate_mass_kg = sc.press.plate.mass_kg;
      e.world.draw.plate_damping_Ns_per_m = sc.press.plate.damping_Ns_per_m;
      e.world.draw.plate_stiffness_N_per_m = sc.press.plate.stiffness_N_per_m;
      e.world.mjcf = world_mjcf(scene, e.world.draw);
    }
  }
  const ModelDir dir(work_dir, e.world.mjcf, scene_textures_dir());
  sc.scene = dir.xml().string();
  if (sc.cloud.source == teleop::CloudSource::kKinect && spec.randomize.enabled)
    sc.cloud.kinect_config = scaled_kinect_config(sc.cloud.kinect_config, e.world.draw.kinect_noise_scale, dir.dir());
  const CameraRecordSettings& cam = spec.record.camera;
  std::string cam_config = resolve_data_path(cam.config).string();
  if (cam.enabled && spec.randomize.enabled) {
    const fs::path sub = dir.dir() / "camera";
    fs::create_directories(sub);
    cam_config = scaled_kinect_config(cam.config, e.world.draw.kinect_noise_scale, sub);
  }

  teleop::RunOptions opt;
  opt.record = false;
  opt.wrist_sensor = true;  // the episode records the wrist F/T
  teleop::Loop loop = teleop::make_loop(sc, opt);
  teleop::LoopState& s = loop.state;
  sim::World& world = s.slave.rig->world();
  const mjModel* m = world.model();
  e.nq = m->nq;
  e.nv = m->nv;
  e.dt_s = loop.model.dt_s;
  e.goal_m = s.task->goal_m();
  Recorder rec;
  if (s.task->contact_signals()) rec.add_press();
  std::unique_ptr<CameraRecorder> camera;
  if (cam.enabled) camera = std::make_unique<CameraRecorder>(world, cam_config, cam.rate_hz, cam.cloud, cam.true_labels, e.plan.world_seed,
                                                          sc.duration_s);
  std::vector<double> state_row(static_cast<std::size_t>(1 + e.nq + e.nv));
  while (!s.done) {
    const bool row = s.tick % e.decimation == 0;
    if (row) {
      const mjData* d = world.data();
      state_row[0] = d->time;
      std::copy(d->qpos, d->qpos + e.nq, state_row.begin() + 1);
      std::copy(d->qvel, d->qvel + e.nv, state_row.begin() + 1 + e.nq);
    }
    if (camera) camera->before_tick(world, s.tick, e.dt_s);
    teleop::step(loop.model, s);
    if (!row) continue;
    record_row(e, rec, state_row, s, sc);
  }
  if (!e.dones.empty()) e.dones.back() = 1;
  const teleop::RunResult r = teleop::finish_run(loop.model, s, 0.0);
  e.obs = std::move(rec.f);
  if (camera) {
    e.has_camera = true;
    e.camera = std::move(camera->data());
  }
  finish_episode(e, r, sc);
  e.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return e;
}

}  // namespace pcavr::dataset
