#include "teleop/loop.hpp"

#include "teleop/kinect_cloud.hpp"
#include "teleop/path_follower.hpp"
#include "teleop/press_contact.hpp"
#include "teleop/video.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "core/error.hpp"
#include "core/files.hpp"
#include "haptics/engine.hpp"
#include "operator/device.hpp"
#include "operator/scripted_operator.hpp"
#include "operator/simulated_operator.hpp"
#include "sim/arm_settings.hpp"
#include "sim/tracking.hpp"

namespace pcavr::teleop {

Vec3 goal_point(const sim::World& world, const std::string& target_body, double tool_radius_m, const std::string& where) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const int body = world.body_id(target_body);
  if (body < 0) throw InputError(where + ": task.target: the scene has no body named '" + target_body + "'");
  double top = -1e9;
  Vec3 centre = Vec3::Zero();
  bool found = false;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body) continue;
    const Vec3 c(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    double half = m->geom_size[3 * g + (m->geom_type[g] == mjGEOM_CYLINDER ? 1 : 2)];
    if (m->geom_type[g] == mjGEOM_SPHERE) half = m->geom_size[3 * g];
    if (c.z() + half > top) {
      top = c.z() + half;
      centre = c;
      found = true;
    }
  }
  if (!found) throw InputError(where + ": task.target: body '" + target_body + "' has no geometry");
  return Vec3(centre.x(), centre.y(), top + tool_radius_m + 0.002);
}

namespace {

int require_site(const sim::World& w, const std::string& name, const std::string& where) {
  const int id = mj_name2id(w.model(), mjOBJ_SITE, name.c_str());
  if (id < 0) throw InputError(where + ": task.start: the scene has no site named '" + name + "'");
  return id;
}

std::unique_ptr<op::Operator> make_operator(const Scenario& sc, const op::MasterSlaveMapping& map, const sim::World& w,
                                            double dt) {
  const auto& o = sc.operator_;
  const op::PathFrame frame = o.frame == "device" ? op::PathFrame::kDevice : op::PathFrame::kWorld;
  if (o.kind == "scripted") {
    sim::ToolPath path = o.path_file.empty() ? op::timed_by_speed(o.waypoints_m, o.speed_m_per_s)
                                             : sim::load_tool_path_csv(resolve_data_path(o.path_file).string());
    return std::make_unique<op::ScriptedOperator>(std::move(path), frame, map);
  }
  if (o.kind == "replay")
    return std::make_unique<op::ScriptedOperator>(sim::load_tool_path_csv(resolve_data_path(o.path_file).string()), frame, map,
                                                  "replay");
  // The operator looks at the scene along the camera's line of sight (MuJoCo cameras look down -z).
  Vec3 view(0, 1, -0.5);
  const int cam = mj_name2id(w.model(), mjOBJ_CAMERA, "kinect");
  if (cam >= 0) {
    const mjtNum* r = w.data()->cam_xmat + 9 * cam;
    view = -Vec3(r[2], r[5], r[8]);
  }
  return std::make_unique<op::SimulatedOperator>(op::operator_profile(o.profile), map, view,
                                                 static_cast<std::uint64_t>(sc.seed) + static_cast<std::uint64_t>(o.seed_offset), dt);
}

// Tracks "within tolerance for the dwell time": returns the entry time once the dwell is complete.
struct DwellDetector {
  double tolerance_m, dwell_s;
  double entered_s = -1;
  double reached_s = -1;
  void update(double t, double distance_m) {
    if (reached_s >= 0) return;
    if (distance_m < tolerance_m) {
      if (entered_s < 0) entered_s = t;
      if (t - entered_s >= dwell_s) reached_s = entered_s;
    } else {
      entered_s = -1;
    }
  }
};

}  // namespace

RunResult run_scenario(const Scenario& sc, const RunOptions& opt) {
  RunResult res;
  sim::World world = sim::World::load(resolve_data_path(sc.scene).string());
  const sim::ArmSettings arm = sim::load_arm_settings(resolve_data_path(sc.arm).string());
  sim::ArmController ctl(world, arm.controller, sim::arm_joint_limits(world, arm));
  const double dt = world.timestep_s();
  if (std::abs(sc.haptics.tick_s - dt) > 1e-12)
    throw InputError(sc.file + ": the haptic tick (" + std::to_string(sc.haptics.tick_s) +
                     " s) must equal the scene's physics timestep (" + std::to_string(dt) + " s)");

  // Start: bring the tool to the start site with the probe as it is (pre-roll, not recorded).
  const int start_site = require_site(world, sc.task.start, sc.file);
  const Vec3 start(world.data()->site_xpos[3 * start_site], world.data()->site_xpos[3 * start_site + 1],
                   world.data()->site_xpos[3 * start_site + 2]);
  const Quat q_tool(world.tcp_rotation());
  res.goal_m = goal_point(world, sc.task.target, sc.haptics.regional.tool_radius_m, sc.file);
  if ((world.tcp_position_m() - start).norm() > 0.002) {
    sim::ContactMonitor pre(world);
    ctl.set_target(start, q_tool);
    sim::run_tracking(world, ctl, pre, nullptr, 6.0);
  }
  world.data()->time = 0;
  ctl.reset(world);
  sim::ContactMonitor contacts(world);
  res.start_m = world.tcp_position_m();

  // The cloud the constraints are built from; in a press task the target is not forbidden.
  const bool env2 = sc.environment == "II";
  std::vector<std::string> exclude;
  if (sc.task.kind == "press") exclude.push_back(sc.task.target);
  // Cloud source: the scene's exact surfaces, or the synthetic Kinect (captured once, or live at
  // rate_hz).
  const bool kinect = sc.cloud.source == "kinect";
  if (kinect && sc.task.kind == "press")
    throw InputError(sc.file + ": cloud.source: kinect is not supported for press tasks (the plate would be forbidden); use scene");
  std::unique_ptr<KinectCloud> camera;
  SceneCloud cloud_now;
  if (kinect) {
    camera = std::make_unique<KinectCloud>(world, resolve_data_path(sc.cloud.kinect_config).string(),
                                           static_cast<std::uint64_t>(sc.seed), sc.cloud.latency_frames, sc.cloud.concurrent);
    mj_forward(world.model(), world.data());  // kinematics of the start state for the render
    const std::string warning = camera->capture(world, res.goal_m, cloud_now);
    if (!warning.empty()) std::fprintf(stderr, "pcavr: camera: %s\n", warning.c_str());
  } else {
    cloud_now = sample_scene_cloud(world, sc.cloud.scene, sc.task.target, exclude);
  }
  res.metrics.cloud_points = cloud_now.cloud.size();
  const op::DeviceSpec dev = op::device_preset(sc.device);
  haptics::HapticsSettings hs = sc.haptics;
  hs.device.peak_force_N = dev.peak_force_N;  // the engine clamps to the device in use
  hs.device.continuous_force_N = dev.continuous_force_N;
  haptics::ConstraintModel model(hs, sc.file);
  model.update_cloud(cloud_now.cloud, cloud_now.clusters);
  const long frame_every = kinect && !sc.cloud.static_cloud ? std::max(1L, std::lround(1.0 / (sc.cloud.rate_hz * dt))) : 0;
  std::unique_ptr<RunVideo> video;
  if (!opt.video_path.empty()) video = std::make_unique<RunVideo>(world, opt.video_path);
  const long video_every = std::max(1L, std::lround(1.0 / (30.0 * dt)));
  haptics::ConstraintState cstate;
  haptics::TickOutput out;

  // Master side.
  op::DeviceState ds;
  ds.p_device_m = sc.operator_.device_start_m;
  op::MasterSlaveMapping map(sc.mapping);
  map.index(op::measured_position(dev, ds), res.start_m);
  // Press task (paper 001): the plate's contact is identified and rendered instead of the VFs.
  std::unique_ptr<PressContact> press;
  if (sc.task.kind == "press") {
    PressSettings ps = sc.press;
    ps.device_max_force_N = dev.peak_force_N;
    press = std::make_unique<PressContact>(world, ps, static_cast<std::uint64_t>(sc.seed), dt);
    res.goal_m.z() -= ps.press_depth_m + 0.002;  // the operator aims below the surface
  }
  std::unique_ptr<op::Operator> oper = make_operator(sc, map, world, dt);

  const long n = std::lround(sc.duration_s / dt);
  if (opt.record) res.trajectory.reserve(static_cast<std::size_t>(n));
  DwellDetector slave{sc.task.tolerance_m, sc.task.dwell_s}, virt{sc.task.tolerance_m, sc.task.dwell_s};
  Vec3 f_cmd_device = Vec3::Zero(), proxy = res.start_m, prev_ree = res.start_m, prev_guidance = Vec3::Zero();
  double jitter_sq = 0, press_sq = 0;
  long press_n = 0;
  const int target_body = world.body_id(sc.task.target);
  PathFollower follower(res.start_m, arm.controller.max_tool_speed_m_per_s, sc.slave_max_lag_m);
  Vec3 v_ff = Vec3::Zero(), slave_cmd = res.start_m;
  Vec3 prev_slave_target = res.start_m;  // what the controller was given last tick
  const auto wall0 = std::chrono::steady_clock::now();
  long k = 0;
  for (; k < n; ++k) {
    const double t = k * dt;
    op::OperatorView view;
    view.t_s = t;
    view.p_device_m = op::measured_position(dev, ds);
    view.v_device_m_per_s = ds.v_device_m_per_s;
    view.p_ree_base_m = proxy;  // the virtual robot on the operator's screen
    view.p_target_base_m = res.goal_m;
    const op::OperatorAction a = oper->act(view);
    if (a.position_driven) op::drive_device(dev, ds, a.p_device_m, f_cmd_device, dt);
    else op::step_device(dev, ds, a.f_hand_device_N, f_cmd_device, dt, a.hand_mass_kg);

    const Vec3 p_encoder_m = op::measured_position(dev, ds);  // device frame, encoder resolution
    map.set_clutch(a.clutch, p_encoder_m);  // re-indexes on release
    const Vec3 hip = map.robot_position_m(p_encoder_m);
    if (env2) {
      haptics::tick(model, cstate, hip, out);
    } else {
      out = haptics::TickOutput{};
      out.proxy_m = hip;
    }
    proxy = out.proxy_m;

    world.begin_step();
    const Vec3 ree = world.tcp_position_m();
    if (frame_every > 0 && k > 0 && k % frame_every == 0) {
      // Camera tick: the frame captured latency_frames periods ago arrives (its processing ran
      // meanwhile, on its worker's thread), and the next one is captured -- first, so that the
      // index rebuild overlaps it.
      const bool arrived = camera->in_flight() >= static_cast<std::size_t>(sc.cloud.latency_frames);
      if (arrived) camera->collect(cloud_now);
      camera->begin(world, res.goal_m);
      if (arrived) {
        model.update_cloud(cloud_now.cloud, cloud_now.clusters);
        ++res.metrics.camera_frames;
      }
    }
    if (video && k % video_every == 0) video->frame(world, cloud_now.cloud, hip, proxy, out.f_device_N, t);
    bool pressing = false;
    if (press) {
      const PressTick pt = press->step(world, hip);
      pressing = pt.in_contact;
      if (pressing) {
        out.f_device_N = pt.f_device_base_N;  // rendered contact replaces the virtual fixtures
        out.f_regional_N = out.f_attractive_N = out.f_repulsive_N = Vec3::Zero();
        press_sq += (pt.f_rendered_N - pt.f_true_N) * (pt.f_rendered_N - pt.f_true_N);
        ++press_n;
        res.metrics.k_hat_N_per_m = pt.theta_hat.z();
      }
    }
    f_cmd_device = map.to_device(out.f_device_N);
    // In a press contact the route is the HIP's depth, which moves in encoder steps (0.055 mm x
    // K): a step commanded to a stiff arm against a stiff contact makes the tool hammer the
    // plate, so the slave takes it through a 30 ms low-pass there (no obstacle corners to cut).
    const bool after_onset = press && press->onset_s() >= 0;
    slave_cmd = after_onset ? Vec3(slave_cmd + std::min(1.0, dt / 0.03) * (proxy - slave_cmd)) : proxy;
    follower.push(slave_cmd);
    Vec3 v_follow;
    // The lag is judged on the controller's reference, which is what joint limits slow down.
    const Vec3 slave_target = follower.advance(ctl.reference_tcp_m(), dt, &v_follow);
    ctl.set_target(slave_target, q_tool);
    // The route moves in encoder steps (0.055 mm x K at the stylus): low-pass the velocity
    // feed-forward (10 ms) so a step does not become a velocity spike the arm hammers with.
    v_ff += std::min(1.0, dt / 0.01) * (v_follow - v_ff);
    ctl.set_target_velocity(v_ff);
    ctl.update(world);
    world.end_step();
    contacts.update(world);

    bool collision = false;
    for (int b = 0; b < world.model()->nbody; ++b)
      if (b != target_body && contacts.touching(b)) collision = true;
    slave.update(t, press ? (pressing ? 0.0 : 1e9) : (ree - res.goal_m).norm());
    virt.update(t, (proxy - res.goal_m).norm());
    auto& mt = res.metrics;
    mt.path_length_m += (ree - prev_ree).norm();
    // ree was read before this tick's step: it answers the target given last tick.
    mt.max_tracking_error_m = std::max(mt.max_tracking_error_m, (ree - prev_slave_target).norm());
    mt.max_slave_lag_m = std::max(mt.max_slave_lag_m, (ree - proxy).norm());
    prev_slave_target = slave_target;
    prev_ree = ree;
    mt.max_force_N = std::max(mt.max_force_N, out.f_device_N.norm());
    // The guidance force the device stage rendered (smoothed, before the clamp): the total minus
    // the regional force would charge the clamp's share of a hard contact to the guidance.
    const Vec3 guidance = env2 ? cstate.device.guidance_N : Vec3::Zero();
    if (k > 0 && !pressing) jitter_sq += (guidance - prev_guidance).squaredNorm();  // guidance only
    prev_guidance = guidance;
    if (opt.record) {
      TickRecord r;
      r.t_s = t;
      r.hip_m = hip;
      r.proxy_m = proxy;
      r.ree_m = ree;
      r.f_regional_N = out.f_regional_N;
      r.f_attractive_N = out.f_attractive_N;
      r.f_repulsive_N = out.f_repulsive_N;
      r.f_device_N = out.f_device_N;
      r.f_contact_N = target_body >= 0 ? sim::arm_contact_force_base_N(world, target_body) : Vec3::Zero();
      r.in_contact = out.in_contact;
      r.collision = collision;
      res.trajectory.push_back(r);
    }
    if (opt.realtime) {
      const auto deadline = wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>((k + 1) * dt));
      if (std::chrono::steady_clock::now() > deadline) ++mt.missed_deadlines;
      else std::this_thread::sleep_until(deadline);
    }
    if (opt.progress && k % 100 == 0) opt.progress(t, sc.duration_s);
    const bool finished = sc.task.kind == "free" ? a.done : (slave.reached_s >= 0 && a.done);
    if (sc.stop_when_done && finished) {
      ++k;
      break;
    }
  }

  if (video) video->finish();
  auto& mt = res.metrics;
  mt.duration_s = k * dt;
  mt.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  mt.reached = slave.reached_s >= 0;
  mt.time_to_target_s = slave.reached_s;
  mt.proxy_time_to_target_s = virt.reached_s;
  mt.guidance_jitter_N = k > 1 ? std::sqrt(jitter_sq / static_cast<double>(k - 1)) : 0.0;
  mt.final_distance_m = (world.tcp_position_m() - res.goal_m).norm();
  if (press) {
    mt.contact_onset_s = press->onset_s();
    mt.rendered_force_rms_error_N = press_n ? std::sqrt(press_sq / static_cast<double>(press_n)) : 0.0;
    mt.k_true_N_per_m = press->cell().plate().stiffness_N_per_m;
  }
  // The papers' constraints protect the tool (the REE); contacts of the other links are
  // reported apart.
  for (const auto& e : contacts.events()) {
    if (e.env_body == sc.task.target) continue;
    res.events.push_back(e);
    const bool tool = std::find(e.arm_bodies.begin(), e.arm_bodies.end(), "tool_link") != e.arm_bodies.end();
    const bool other = std::any_of(e.arm_bodies.begin(), e.arm_bodies.end(), [](const std::string& b) { return b != "tool_link"; });
    if (tool) {
      ++mt.collisions;
      mt.max_penetration_m = std::max(mt.max_penetration_m, e.peak_penetration_m);
    }
    if (other) ++mt.link_collisions;
  }
  if (const auto* sim_op = dynamic_cast<const op::SimulatedOperator*>(oper.get())) {
    mt.submovements = sim_op->submovements();
    mt.hand_effort_Ns = sim_op->hand_effort_Ns();
  }
  return res;
}

}  // namespace pcavr::teleop
