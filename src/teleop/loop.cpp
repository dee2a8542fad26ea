#include "teleop/loop.hpp"

#include <chrono>
#include <cmath>
#include <thread>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/interrupt.hpp"
#include "operator/simulated_operator.hpp"
#include "sim/ft_sensor.hpp"

namespace pcavr::teleop {

namespace {

Vec3 site_position_m(const sim::World& w, const std::string& name, const std::string& where) {
  const int id = mj_name2id(w.model(), mjOBJ_SITE, name.c_str());
  if (id < 0) throw InputError(where + ": task.start: the scene has no site named '" + name + "'");
  const mjtNum* p = w.data()->site_xpos + 3 * id;
  return Vec3(p[0], p[1], p[2]);
}

}  // namespace

bool missed_deadline(std::chrono::steady_clock::time_point wall0, long ticks_done, double dt_s) {
  const auto deadline =
      wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(ticks_done * dt_s));
  if (std::chrono::steady_clock::now() > deadline) return true;
  std::this_thread::sleep_until(deadline);
  return false;
}

Loop make_loop(const Scenario& sc, const RunOptions& opt) {
  std::unique_ptr<sim::Rig> rig = load_rig(sc);
  sim::World& world = rig->world();
  const double dt = world.timestep_s();
  // Start: bring the tool to the start site with the probe as it is (pre-roll, not recorded).
  const Vec3 start_site = site_position_m(world, sc.task.start, sc.file);
  const Quat q_tool(world.tcp_rotation());
  const Vec3 target_goal = sc.task.target.point_m ? *sc.task.target.point_m
                                                  : goal_point(world, sc.task.target.body, sc.haptics.regional.tool_radius_m, sc.file);
  rig->settle_tool_at(start_site, q_tool);
  // Only the press task reads the wrist F/T sensor (press_contact.cpp); elsewhere its
  // post-constraint pass is skipped (results unchanged: no other stage reads sensordata).
  world.set_sensors(opt.wrist_sensor || sc.task.kind == TaskKind::kPress);

  LoopModel m;
  m.scenario = sc;
  m.dt_s = dt;
  m.ticks = std::lround(sc.duration_s / dt);
  m.stop_when_done = sc.stop_when_done;
  m.start_m = world.tcp_position_m();
  m.master = make_master_model(sc, dt);
  m.constraints = make_constraints_model(sc);
  m.slave = make_slave_model(sc, *rig, q_tool);
  m.link = make_link_model(sc.link, dt, sc.press.force_scale);
  m.recording = make_recording_model(opt.record, m.slave.target_body, dt);

  std::unique_ptr<Task> task = make_task(sc, world, target_goal, m.master.device.peak_force_N);
  m.sensing = make_sensing_model(sc, dt, task->goal_m());
  SensingState sensing = make_sensing_state(sc, m.sensing, world, task->unforbidden_bodies());
  ConstraintsState constraints = make_constraints_state(sc, sensing.cloud, task->target_forbidden());
  if (sc.haptics.regional.tool_body) set_tool_body(constraints, world, q_tool);
  RecordingState recording = make_recording_state(m.recording, world, opt.video_path, opt.trajectory_path, m.ticks);
  MasterState master = make_master_state(sc, m.master, world, m.start_m);
  MetricsState metrics = make_metrics_state(m.start_m);
  metrics.m.cloud_points = sensing.cloud.cloud.size();
  TickRecord last;
  last.proxy_m = last.hip_m = last.ree_m = m.start_m;
  LoopState s{0,
              false,
              std::move(master),
              std::move(constraints),
              std::move(sensing),
              std::move(task),
              make_slave_state(sc, std::move(rig)),
              make_link_state(m.link, static_cast<std::uint64_t>(sc.seed), m.start_m),
              std::move(metrics),
              std::move(recording),
              last,
              make_faults_state(sc.faults)};
  m.faults = sc.faults;
  return Loop{std::move(m), std::move(s)};
}

SlaveSensed slave_sense(const LoopModel& m, LoopState& s, bool offer_frames) {
  sim::World& world = s.slave.rig->world();
  SlaveSensed out;
  out.ree_base_m = slave_begin(s.slave);
  const double t = static_cast<double>(s.tick) * m.dt_s;
  if (faults_sensing_step(m.faults, s.faults, m.sensing, s.sensing, world, s.tick, t, m.scenario.seed) && offer_frames)
    s.link.frames.offer(s.tick, std::move(s.sensing.frame));
  out.contact = s.task->sense(world);
  out.f_wrist_base_N = world.sensors_on() ? sim::wrist_contact_force_base_N(world) : Vec3::Zero();
  return out;
}

void end_tick(const LoopModel& m, LoopState& s, const TickEnd& e) {
  const double t = static_cast<double>(s.tick) * m.dt_s;
  const haptics::TickOutput& out = e.out;
  // MuJoCo's warnings and the force's health, every tick; the faults' records.
  faults_end_tick(m.faults, s.faults, s.slave.rig->world(), t, out.f_device_N, m.master.device.peak_force_N, out.proxy_m,
                  e.ree_base_m);
  s.task->observe(t, e.ree_base_m, out.proxy_m, e.rendering);
  metrics_step(s.metrics, {e.ree_base_m, out.proxy_m, e.slave.target_m, out.f_device_N, s.constraints.tick.device.guidance_N,
                           e.rendering});
  s.last = TickRecord{t, e.hip_base_m, out.proxy_m, e.ree_base_m, out.f_regional_N, out.f_attractive_N, out.f_repulsive_N,
                      out.f_device_N, Vec3::Zero(), out.in_contact, e.slave.collision};
  record_step(m.recording, s.recording, s.slave.rig->world(), s.last, s.sensing.cloud.cloud, s.tick);
  if (e.master_done && s.metrics.m.operator_done_s < 0) s.metrics.m.operator_done_s = t;
  ++s.tick;
  s.done = s.tick >= m.ticks || (m.stop_when_done && s.task->finished(e.master_done));
}

void step(const LoopModel& m, LoopState& s) {
  const double t = static_cast<double>(s.tick) * m.dt_s;
  // The operator's screen: the virtual robot (the proxy), the goal and the latest cloud; under
  // its hand, last tick's device force.
  std::int32_t target_label = -1;
  for (const auto& c : s.sensing.cloud.clusters)
    if (c.is_target) target_label = c.label;
  faults_begin_tick(m.faults, s.faults, *s.slave.rig, t);
  MasterOutput master = master_step(
      m.master, s.master, {t, s.last.proxy_m, s.task->goal_m(), &s.sensing.cloud.cloud, target_label, s.last.f_device_N});
  master.hip_base_m = faults_hip(m.faults, s.faults, t, master.hip_base_m);  // a lost packet holds the HIP
  haptics::TickOutput out = constraints_step(m.constraints, s.constraints, master.hip_base_m);
  // Slave side: state, camera, contact measurement -> link.
  const SlaveSensed sensed = slave_sense(m, s, true);
  slave_send(m.link, s.link, s.tick, sensed.ree_base_m, sensed.f_wrist_base_N, sensed.contact);
  // Master side: what has arrived; the rendered contact, kept passive, within the device's limits.
  if (std::optional<SceneCloud> frame = s.link.frames.receive(s.tick)) {
    s.sensing.cloud = std::move(*frame);
    ++s.sensing.frames;
    update_constraints(s.constraints, s.sensing.cloud);
  }
  const FeedbackMsg& fb = master_receive(m.link, s.link, s.tick);
  const Vec3 f_reflected = reflected_force(m.link, s.link, s.tick, out.proxy_m);
  const bool rendering = s.task->render_contact(fb.contact, master.hip_base_m, f_reflected, out);
  const Vec3 f_passive_N = master_passivity(m.link, s.link, out.f_device_N, rendering);
  out.f_device_N = command_force(  // what the device renders; a lost device packet ramps it to zero
      m.master, s.master, faults_force(m.faults, s.faults, t, f_passive_N, s.last.f_device_N, m.master.device.peak_force_N, m.dt_s));
  master_send(m.link, s.link, s.tick, out.proxy_m, master.hip_base_m, out.f_device_N, rendering);
  // Slave side: the route as received -> the arm.
  const Vec3 route_m = slave_route(m.link, s.link, s.tick, sensed.contact);
  faults_before_slave_end(m.faults, s.faults, *s.slave.rig);  // the following-error guard
  const SlaveOutput slave = slave_end(m.slave, s.slave, route_m);
  end_tick(m, s, {master.hip_base_m, out, sensed.ree_base_m, slave, rendering, master.done});
}

RunResult finish_run(const LoopModel& m, LoopState& s, double wall_s) {
  RunResult r;
  if (s.recording.file) r.trajectory_file = s.recording.file->path().string();
  finish_recording(s.recording);
  RunMetrics& mt = s.metrics.m;
  mt.duration_s = static_cast<double>(s.tick) * m.dt_s;
  mt.wall_s = wall_s;
  mt.reached = s.task->reached_s() >= 0;
  mt.time_to_target_s = s.task->reached_s();
  mt.proxy_time_to_target_s = s.task->proxy_reached_s();
  mt.final_distance_m = (s.slave.rig->world().tcp_position_m() - s.task->goal_m()).norm();
  mt.camera_frames = s.sensing.frames;
  s.task->finish(mt);
  if (const auto* sim_op = dynamic_cast<const op::SimulatedOperator*>(s.master.oper.get())) {
    mt.submovements = sim_op->submovements();
    mt.primary_reach_s = sim_op->route_done_s();
    mt.hand_effort_Ns = sim_op->hand_effort_Ns();
  }
  r.events = finish_metrics(s.metrics, s.slave.rig->contacts().events(), m.scenario.task.target.body);
  r.metrics = mt;
  r.trajectory = std::move(s.recording.trajectory);
  r.goal_m = s.task->goal_m();
  r.start_m = m.start_m;
  r.view = s.sensing.cloud.view;
  r.link = finish_link(m.link, s.link);
  r.metrics.passivity_energy_min_J = std::min(r.link.master_observer_min_J, r.link.slave_observer_min_J);
  r.metrics.passivity_dissipated_J = r.link.master_dissipated_J + r.link.slave_dissipated_J;
  r.metrics.passivity_pc_ticks = r.link.master_pc_ticks + r.link.slave_pc_ticks;
  r.metrics.link_drift_max_m = r.link.drift_max_m;
  r.metrics.link_drift_final_m = r.link.drift_final_m;
  r.metrics.press_speed_rms_m_per_s = r.link.press_speed_rms_m_per_s;
  r.faults = m.faults;
  r.fault_records = s.faults.records;
  r.force_health = s.faults.health;
  return r;
}

RunResult run_scenario(const Scenario& sc, const RunOptions& opt) {
  Loop loop = make_loop(sc, opt);
  const auto wall0 = std::chrono::steady_clock::now();
  while (!loop.state.done) {
    if (opt.interruptible && interrupted()) throw_interrupted("at t = " + std::to_string(loop.state.last.t_s) + " s");
    step(loop.model, loop.state);
    if (opt.realtime && missed_deadline(wall0, loop.state.tick, loop.model.dt_s)) ++loop.state.metrics.m.missed_deadlines;
    if (opt.progress && (loop.state.tick - 1) % 100 == 0) opt.progress(loop.state.last.t_s, sc.duration_s);
  }
  return finish_run(loop.model, loop.state, std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
}

}  // namespace pcavr::teleop
