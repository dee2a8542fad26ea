#include "teleop/outputs.hpp"

#include <cmath>

#include "cloud/image_io.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "core/files.hpp"

namespace pcavr::teleop {

namespace {

template <class E>
std::string name(E value) {
  return std::string(config::name_of(value));
}

}  // namespace

std::string trajectory_csv(const RunResult& r) {
  std::string s = trajectory_csv_header();
  s.reserve(s.size() + r.trajectory.size() * 260);
  for (const auto& row : r.trajectory) append_trajectory_row(s, row);
  return s;
}

std::map<std::string, double> metric_values(const RunMetrics& m) {
  return {{"reached", m.reached ? 1.0 : 0.0},
          {"time_to_target_s", m.time_to_target_s},
          {"proxy_time_to_target_s", m.proxy_time_to_target_s},
          {"collisions", static_cast<double>(m.collisions)},
          {"link_collisions", static_cast<double>(m.link_collisions)},
          {"max_penetration_m", m.max_penetration_m},
          {"max_force_N", m.max_force_N},
          {"path_length_m", m.path_length_m},
          {"max_tracking_error_m", m.max_tracking_error_m},
          {"max_slave_lag_m", m.max_slave_lag_m},
          {"guidance_jitter_N", m.guidance_jitter_N},
          {"missed_deadlines", static_cast<double>(m.missed_deadlines)},
          {"final_distance_m", m.final_distance_m},
          {"duration_s", m.duration_s},
          {"submovements", static_cast<double>(m.submovements)},
          {"hand_effort_Ns", m.hand_effort_Ns},
          {"contact_onset_s", m.contact_onset_s},
          {"rendered_force_rms_error_N", m.rendered_force_rms_error_N},
          {"k_hat_N_per_m", m.k_hat_N_per_m},
          {"k_true_N_per_m", m.k_true_N_per_m},
          {"passivity_energy_min_J", m.passivity_energy_min_J},
          {"passivity_dissipated_J", m.passivity_dissipated_J},
          {"passivity_pc_ticks", static_cast<double>(m.passivity_pc_ticks)},
          {"link_drift_max_m", m.link_drift_max_m},
          {"link_drift_final_m", m.link_drift_final_m},
          {"press_speed_rms_m_per_s", m.press_speed_rms_m_per_s}};
}

namespace {

Json channel_json(const ChannelStats& c) {
  Json j = Json::object();
  j["sent"] = c.sent;
  j["lost"] = c.lost;
  j["delivered"] = c.delivered;
  j["stale"] = c.stale;
  j["mean_delay_s"] = c.delivered ? c.sum_delay_s / static_cast<double>(c.delivered) : 0.0;
  j["max_delay_s"] = c.max_delay_s;
  return j;
}

Json port_json(const PortEnergy& e, double observer_min_J, double dissipated_J, long pc_ticks) {
  Json j = Json::object();
  j["energy_in_J"] = e.in_J;
  j["energy_out_J"] = e.out_J;
  j["observer_min_J"] = observer_min_J;
  j["dissipated_J"] = dissipated_J;
  j["controller_ticks"] = pc_ticks;
  return j;
}

// What the link and passivity control did (slave units): per direction, per port, the frames.
Json link_json(const LinkSettings& s, const LinkMetrics& l) {
  Json j = Json::object();
  j["delay_s"] = s.channel.delay_s;
  j["jitter_s"] = s.channel.jitter_s;
  j["rate_hz"] = s.channel.rate_hz;
  j["loss"] = name(s.channel.loss.model);
  j["passivity"] = name(s.passivity);
  j["to_slave"] = channel_json(l.to_slave);
  j["to_master"] = channel_json(l.to_master);
  Json f = Json::object();
  f["offered"] = l.frames.offered;
  f["dropped_busy"] = l.frames.dropped_busy;
  f["lost"] = l.frames.lost;
  f["delivered"] = l.frames.delivered;
  f["stale"] = l.frames.stale;
  f["mean_delay_s"] = l.frames.delivered ? l.frames.sum_delay_s / static_cast<double>(l.frames.delivered) : 0.0;
  f["max_delay_s"] = l.frames.max_delay_s;
  j["frames"] = f;
  j["master_port"] = port_json(l.master_port, l.master_observer_min_J, l.master_dissipated_J, l.master_pc_ticks);
  j["slave_port"] = port_json(l.slave_port, l.slave_observer_min_J, l.slave_dissipated_J, l.slave_pc_ticks);
  j["drift_max_m"] = l.drift_max_m;
  j["drift_final_m"] = l.drift_final_m;
  j["press_speed_rms_m_per_s"] = l.press_speed_rms_m_per_s;
  return j;
}

// A run over UDP: the datagrams and what they were, the master's silences, how the run ended.
Json udp_json(const UdpRunMetrics& u, long missed_deadlines) {
  const UdpStats& d = u.datagrams;
  Json j = Json::object();
  j["bind"] = u.bind;
  j["master"] = u.master;
  j["received"] = d.received;
  j["accepted"] = d.accepted;
  j["malformed"] = d.malformed;
  j["out_of_order"] = d.out_of_order;
  j["duplicate"] = d.duplicate;
  j["foreign"] = d.foreign;
  j["superseded"] = d.superseded;
  j["feedback_sent"] = d.sent;
  j["feedback_send_errors"] = d.send_errors;
  j["held_ticks"] = u.held_ticks;
  j["silent_intervals"] = u.silent_intervals;
  j["silent_total_s"] = u.silent_total_s;
  j["silent_max_s"] = u.silent_max_s;
  j["first_silent_s"] = u.first_silent_s >= 0 ? Json(u.first_silent_s) : Json();
  j["master_lost"] = u.master_lost;
  j["lost_after_s"] = u.lost_after_s;
  j["end_after_s"] = u.end_after_s;
  j["missed_deadlines"] = missed_deadlines;
  return j;
}

}  // namespace

Json metrics_json(const Scenario& sc, const RunResult& r) {
  const RunMetrics& m = r.metrics;
  Json j = Json::object();
  j["scenario"] = sc.name;
  j["environment"] = name(sc.environment);
  j["method"] = sc.environment == Environment::kII ? name(sc.haptics.guidance.method) : std::string("none");
  j["operator"] = sc.operator_.kind == OperatorKind::kSimulated ? name(sc.operator_.kind) + ":" + sc.operator_.profile
                                                               : name(sc.operator_.kind);
  j["task"] = name(sc.task.kind);
  j["target"] = sc.task.target.str();
  j["seed"] = sc.seed;
  j["reached"] = m.reached;
  j["time_to_target_s"] = m.reached ? Json(m.time_to_target_s) : Json();
  j["proxy_time_to_target_s"] = m.proxy_time_to_target_s >= 0 ? Json(m.proxy_time_to_target_s) : Json();
  j["operator_done_s"] = m.operator_done_s >= 0 ? Json(m.operator_done_s) : Json();
  j["collisions"] = m.collisions;
  j["link_collisions"] = m.link_collisions;
  j["max_penetration_m"] = m.max_penetration_m;
  j["max_force_N"] = m.max_force_N;
  j["path_length_m"] = m.path_length_m;
  j["max_tracking_error_m"] = m.max_tracking_error_m;
  j["max_slave_lag_m"] = m.max_slave_lag_m;
  j["guidance_jitter_N"] = m.guidance_jitter_N;
  j["missed_deadlines"] = m.missed_deadlines;
  j["final_distance_m"] = m.final_distance_m;
  j["duration_s"] = m.duration_s;
  j["submovements"] = m.submovements;
  j["hand_effort_Ns"] = m.hand_effort_Ns;
  if (sc.operator_.kind == OperatorKind::kSimulated)
    j["primary_reach_s"] = m.primary_reach_s >= 0 ? Json(m.primary_reach_s) : Json();
  j["cloud_points"] = m.cloud_points;
  if (sc.task.kind == TaskKind::kPress) {
    j["contact_onset_s"] = m.contact_onset_s >= 0 ? Json(m.contact_onset_s) : Json();
    j["rendered_force_rms_error_N"] = m.rendered_force_rms_error_N;
    j["k_hat_N_per_m"] = m.k_hat_N_per_m;
    j["k_true_N_per_m"] = m.k_true_N_per_m;
  }
  // The link's record where it can say something: a real link, passivity control, or a force
  // that crosses it (shipped runs without one keep their metrics.json as it was).
  if (!r.link.ideal || sc.link.passivity != Passivity::kNone ||
      (sc.task.kind == TaskKind::kPress && sc.press.feedback == PressFeedback::kForce))
    j["link"] = link_json(sc.link, r.link);
  if (r.udp) j["udp"] = udp_json(*r.udp, m.missed_deadlines);
  Json goal = Json::array();
  for (int i = 0; i < 3; ++i) goal.push_back(r.goal_m[i]);
  j["goal_m"] = goal;
  Json events = Json::array();
  for (const auto& e : r.events) {
    Json ev = Json::object();
    ev["body"] = e.env_body;
    Json links = Json::array();
    for (const auto& l : e.arm_bodies) links.push_back(l);
    ev["arm_links"] = links;
    ev["start_s"] = e.start_s;
    ev["duration_s"] = e.duration_s();
    ev["peak_penetration_m"] = e.peak_penetration_m;
    ev["peak_normal_force_N"] = e.peak_normal_force_N;
    events.push_back(ev);
  }
  j["collision_events"] = events;
  if (!r.faults.empty()) add_faults_json(j, r.faults, r.fault_records, r.force_health);  // only with a faults: block
  Json versions = Json::object();
  versions["pcavr"] = PCAVR_VERSION;
  versions["mujoco"] = mj_versionString();
  j["versions"] = versions;
  return j;
}

std::string summary_paragraph(const Scenario& sc, const RunResult& r) {
  const RunMetrics& m = r.metrics;
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  const bool simulated = sc.operator_.kind == OperatorKind::kSimulated;
  o << sc.name << ": " << (simulated ? sc.operator_.profile + " simulated operator" : name(sc.operator_.kind) + " operator")
    << ", environment " << name(sc.environment)
    << (sc.environment == Environment::kII ? " (regional + " + name(sc.haptics.guidance.method) + " guidance)" : " (visual only)")
    << ", " << name(sc.task.kind) << " " << sc.task.target.str() << ". ";
  if (sc.task.kind != TaskKind::kFree) {
    if (m.reached) o << "Reached the target in " << m.time_to_target_s << " s";
    else o << "Did not reach the target within " << m.duration_s << " s (" << 1000 * m.final_distance_m << " mm away at the end)";
    o << "; ";
  } else {
    o << "Moved for " << m.duration_s << " s; ";
  }
  o << m.collisions << " tool collision" << (m.collisions == 1 ? "" : "s");
  if (m.collisions) o << " (deepest " << 1000 * m.max_penetration_m << " mm)";
  if (m.link_collisions) o << " and " << m.link_collisions << " of other arm links";
  o << ", path " << m.path_length_m << " m, peak device force " << m.max_force_N << " N, guidance jitter "
    << 1000 * m.guidance_jitter_N << " mN/tick";
  if (simulated) o << ", " << m.submovements << " submovements";
  o << ". Simulated " << m.duration_s << " s in " << m.wall_s << " s wall (" << (m.wall_s > 0 ? m.duration_s / m.wall_s : 0.0)
    << "x real time).";
  return o.str();
}

// The camera's last seen-free view for scripts/plot_seen_free.py: seen_free_range.png (16-bit
// range along each pixel's ray, 5000 per m, 0 where none), seen_free_class.png (per pixel + 1:
// 0 a measured surface, 1 a ray without a reading (unseen), 2 imposing nothing: the arm, the
// target) and seen_free_view.json (intrinsics, camera pose in the base frame).
void write_seen_free_view(const std::filesystem::path& dir, const cloud::DepthView& v) {
  cloud::DepthImage range;
  cloud::LabelImage cls;
  range.width = cls.width = v.K.width;
  range.height = cls.height = v.K.height;
  range.z_m.resize(v.range_m.size());
  cls.id.resize(v.range_m.size());
  for (std::size_t i = 0; i < v.range_m.size(); ++i) {
    const float r = v.range_m[i];
    const bool none = !std::isfinite(r);
    range.z_m[i] = none ? 0.0f : r;
    cls.id[i] = none ? 2 : r == cloud::DepthView::kHole ? 1 : 0;
  }
  cloud::write_depth_png((dir / "seen_free_range.png").string(), range);
  cloud::write_label_png((dir / "seen_free_class.png").string(), cls);
  Json j = Json::object();
  j["width"] = v.K.width;
  j["height"] = v.K.height;
  j["fx_px"] = v.K.fx_px;
  j["fy_px"] = v.K.fy_px;
  j["cx_px"] = v.K.cx_px;
  j["cy_px"] = v.K.cy_px;
  Json::Array rows;
  for (int r = 0; r < 4; ++r) rows.push_back(Json(Json::Array{v.T_cloud_cam(r, 0), v.T_cloud_cam(r, 1), v.T_cloud_cam(r, 2), v.T_cloud_cam(r, 3)}));
  j["T_base_cam"] = Json(rows);
  write_file_atomic(dir / "seen_free_view.json", j.dump() + "\n");
}

std::vector<std::filesystem::path> write_run_outputs(const std::filesystem::path& dir, const Scenario& sc,
                                                     const RunResult& r, bool plots) {
  make_output_dir(dir);
  if (r.trajectory_file.empty()) write_file_atomic(dir / "trajectory.csv", trajectory_csv(r));
  write_file_atomic(dir / "metrics.json", metrics_json(sc, r).dump());
  if (!r.view.empty()) write_seen_free_view(dir, r.view);
  std::vector<std::filesystem::path> written;
  if (!plots) return written;
  const auto script = source_root() / "scripts" / "plot_run.py";
  const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + dir.string() + "' >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    std::fprintf(stderr, "pcavr run: warning: plots not written (%s failed; is python3-matplotlib installed?)\n",
                 script.c_str());
    return written;
  }
  if (!r.view.empty()) {
    const auto seen = source_root() / "scripts" / "plot_seen_free.py";
    const std::string seen_cmd = "/usr/bin/python3 '" + seen.string() + "' '" + dir.string() + "' >/dev/null 2>&1";
    if (std::system(seen_cmd.c_str()) != 0) std::fprintf(stderr, "pcavr run: warning: %s failed\n", seen.c_str());
  }
  for (const char* f : {"routes.png", "forces.png", "seen_free.png"})
    if (std::filesystem::exists(dir / f)) written.push_back(dir / f);
  return written;
}

}  // namespace pcavr::teleop
