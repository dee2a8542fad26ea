#include "contact/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "contact/contact_cell.hpp"
#include "contact/measurement.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "core/rng.hpp"
#include "estimation/render.hpp"
#include "haptics/device_spec.hpp"
#include "sim/ft_sensor.hpp"
#include "sim/rig.hpp"

namespace pcavr::contact {

namespace {

// Commanded tool centre point height (m, base frame) of the scripted press at time t.
double press_target_z(const MotionSettings& mo, double z_contact_m, double t) {
  const double t_touch = mo.hold_s + mo.start_gap_m / mo.approach_speed_m_per_s;
  const double t_reach = t_touch + mo.press_depth_m / mo.press_speed_m_per_s;
  const double depth = t < t_touch ? -mo.start_gap_m + mo.approach_speed_m_per_s * std::max(0.0, t - mo.hold_s)
                                   : std::min(mo.press_speed_m_per_s * (t - t_touch), mo.press_depth_m);
  double sine = 0;
  if (t > t_reach) {
    const double u = mo.fade_in_s > 0 ? std::min(1.0, (t - t_reach) / mo.fade_in_s) : 1.0;
    const double envelope = u * u * (3 - 2 * u);  // smoothstep fade-in
    for (std::size_t i = 0; i < mo.frequencies_hz.size(); ++i)
      sine += mo.amplitudes_m[i] * std::sin(2 * std::numbers::pi * mo.frequencies_hz[i] * (t - t_reach) + mo.phases_rad[i]);
    sine *= envelope;
  }
  return z_contact_m - depth - sine;
}

PlateSettings apply_event(PlateSettings p, const ContactEvent& e) {
  if (std::isfinite(e.mass_kg)) p.mass_kg = e.mass_kg;
  if (std::isfinite(e.damping_Ns_per_m)) p.damping_Ns_per_m = e.damping_Ns_per_m;
  if (std::isfinite(e.stiffness_N_per_m)) p.stiffness_N_per_m = e.stiffness_N_per_m;
  return p;
}

void compute_metrics(const ContactScenario& sc, ContactRun& run) {
  std::vector<double> bounds;  // segment starts
  bounds.push_back(run.onset_s);
  for (const auto& e : sc.events)
    if (e.t_s > run.onset_s) bounds.push_back(e.t_s);
  const double t_end = run.rows.empty() ? 0 : run.rows.back().t_s;
  for (int j = 0; j < kMethods; ++j) {
    MethodMetrics& mm = run.metrics[j];
    double sum_sq = 0, sum_sq_r = 0;
    long n = 0, clamped = 0;
    for (const Row& r : run.rows) {
      if (!r.in_contact) continue;
      const double e = r.m[j].f_pred_N - r.f_true_filt_N;
      const double er = r.m[j].f_render_N - r.f_true_N;
      sum_sq += e * e;
      sum_sq_r += er * er;
      mm.max_error_N = std::max(mm.max_error_N, std::abs(e));
      mm.render_max_error_N = std::max(mm.render_max_error_N, std::abs(er));
      if (r.m[j].render_clamped) ++clamped;
      ++n;
    }
    if (n) {
      mm.rms_error_N = std::sqrt(sum_sq / n);
      mm.render_rms_error_N = std::sqrt(sum_sq_r / n);
      mm.render_clamped_fraction = static_cast<double>(clamped) / n;
    }
    if (run.onset_s < 0) continue;
    for (std::size_t s = 0; s < bounds.size(); ++s) {
      SegmentMetrics seg;
      seg.t_start_s = bounds[s];
      seg.t_end_s = s + 1 < bounds.size() ? bounds[s + 1] : t_end;
      double ssq = 0;
      long cnt = 0, half = 0;
      double t_in = -1;
      Vec3 rel_sum = Vec3::Zero();
      for (const Row& r : run.rows) {
        if (r.t_s < seg.t_start_s || r.t_s >= seg.t_end_s || !r.in_contact) continue;
        seg.theta_true = r.theta_true;
        const double e = r.m[j].f_pred_N - r.f_true_filt_N;
        ssq += e * e;
        ++cnt;
        seg.max_error_N = std::max(seg.max_error_N, std::abs(e));
        const bool in = std::abs(r.m[j].theta[2] - r.theta_true[2]) <= 0.05 * std::abs(r.theta_true[2]);
        if (in && t_in < 0) t_in = r.t_s - seg.t_start_s;
        if (!in) t_in = -1;
        if (r.t_s >= 0.5 * (seg.t_start_s + seg.t_end_s)) {
          rel_sum += (r.m[j].theta - r.theta_true).cwiseAbs().cwiseQuotient(r.theta_true.cwiseAbs());
          ++half;
        }
      }
      if (cnt) seg.rms_error_N = std::sqrt(ssq / cnt);
      seg.convergence_s = t_in < 0 ? t_in : std::round(t_in * 1e9) / 1e9;  // whole samples, without fp noise
      if (half) seg.param_rel_error = rel_sum / static_cast<double>(half);
      mm.segments.push_back(seg);
    }
  }
}

}  // namespace

ContactRun run_contact_scenario(const ContactScenario& sc) {
  const auto wall0 = std::chrono::steady_clock::now();
  sim::Rig rig(resolve_data_path(sc.scene).string(), resolve_data_path(sc.arm).string());
  sim::World& world = rig.world();
  if (std::abs(world.timestep_s() - 1e-3) > 1e-12)
    throw InputError(sc.scene + ": the contact cell must step at 1 ms (option timestep=\"0.001\"), it has " +
                     std::to_string(world.timestep_s()));
  world.reset("home");
  ContactCell cell(world);
  cell.set_plate(sc.plate);
  mj_forward(world.model(), world.data());
  // The reference restarts at the pose with the plate in place.
  sim::ArmController& controller = rig.controller();
  controller.reset(world);
  const Vec3 p_home = world.tcp_position_m();
  const Quat q_home(world.tcp_rotation());

  const MeasurementSettings& me = sc.measurement;
  Rng rng = make_rng(static_cast<std::uint64_t>(sc.seed), 1);
  std::normal_distribution<double> gauss(0.0, 1.0);
  OnsetDetector onset(me.onset_force_N, me.onset_samples, me.touch_force_N, me.touch_quiet_samples);
  SignalConditioner cond(me.filter_cutoff_hz, 1000.0);
  LowPass2State truth_lp;
  const int decimation = static_cast<int>(std::lround(1000.0 / sc.estimators.rate_hz));

  estimation::Ewrls ewrls(sc.estimators.ewrls);
  estimation::Bsls bsls(sc.estimators.bsls);
  estimation::Affrls affrls(sc.estimators.affrls);

  ContactRun run;
  const long steps = std::lround(sc.duration_s / world.timestep_s());
  run.rows.reserve(static_cast<std::size_t>(steps));
  std::size_t next_event = 0;
  double sum_sq_model = 0;
  long n_model = 0, since_onset = 0;
  const double dt = world.timestep_s();
  // Raw values of the previous sample (the conditioned output refers to it).
  Row prev;
  bool have_prev = false;
  const double device_peak_N = haptics::device_preset(sc.render.device).peak_force_N;  // the device renders no more
  for (long n = 0; n < steps; ++n) {
    const double t = n * dt;
    while (next_event < sc.events.size() && sc.events[next_event].t_s <= t + 1e-12)
      cell.set_plate(apply_event(cell.plate(), sc.events[next_event++]));
    Vec3 target = p_home;
    target.z() = press_target_z(sc.motion, cell.contact_height_m(), t);
    controller.set_target(target, q_home);
    world.begin_step();
    Row row;
    row.t_s = t;
    row.x_true_m = cell.x_m();
    row.xd_true_m_per_s = cell.xd_m_per_s();
    row.theta_true = estimation::MdsParams{cell.plate().mass_kg, cell.plate().damping_Ns_per_m, cell.plate().stiffness_N_per_m}.theta();
    const double z_enc = cell.encoder_tcp_z_m(me.encoder_counts_per_rev);
    controller.update(world);
    world.end_step();
    // After mj_step2: contacts, constraint forces and sensors belong to the state read above.
    const double xd_next = cell.xd_m_per_s();
    row.xdd_true_m_per_s2 = (xd_next - row.xd_true_m_per_s) / dt;
    row.f_true_N = cell.contact_force_down_N();
    row.penetration_m = cell.penetration_m();
    run.max_penetration_m = std::max(run.max_penetration_m, row.penetration_m);
    if (row.f_true_N > 0 && run.true_touch_s < 0) run.true_touch_s = t;
    if (row.f_true_N > 0.5) {
      // Exact MDS balance of the plate under MuJoCo's implicit damping (b acts on the new velocity).
      const double mds = row.theta_true[0] * row.xdd_true_m_per_s2 + row.theta_true[1] * xd_next + row.theta_true[2] * row.x_true_m;
      sum_sq_model += (row.f_true_N - mds) * (row.f_true_N - mds);
      ++n_model;
    }
    const double f_sensor = sim::wrist_contact_force_base_N(world).z();
    row.f_meas_N = quantise(f_sensor + me.ft_noise_N * gauss(rng), me.ft_resolution_N);

    if (onset.step(row.f_meas_N, z_enc)) {
      run.onset_s = t;
      cond.reset(onset.z0_m() - z_enc, row.f_meas_N);
      truth_lp.reset(row.f_true_N);
      since_onset = 0;
    }
    if (onset.in_contact()) {
      row.x_meas_m = onset.z0_m() - z_enc;
      const Conditioned c = cond.step(row.x_meas_m, row.f_meas_N);
      const double f_true_filt = truth_lp.step(cond.filter(), row.f_true_N);
      // The conditioned sample is the previous row's: fill that row and emit it.
      if (have_prev && c.valid) {
        prev.phi = c.phi;
        prev.f_filt_N = c.f_N;
        prev.in_contact = c.f_N > me.release_force_N;
        if (prev.in_contact && (since_onset++ % decimation) == 0) {
          ewrls.update(c.phi, c.f_N);
          bsls.update(c.phi, c.f_N);
          affrls.update(c.phi, c.f_N);
          prev.updated = true;
        }
      }
      const std::array<Vec3, kMethods> th{ewrls.theta(), bsls.theta(), affrls.theta()};
      const Vec3 phi_master = estimation::mds_regressor(prev.x_true_m, prev.xd_true_m_per_s, prev.xdd_true_m_per_s2);
      for (int j = 0; j < kMethods; ++j) {
        prev.m[j].theta = th[j];
        prev.m[j].f_pred_N = estimation::mds_force_N(th[j], prev.phi);
        // Master side: m̂ẍ + b̂ẋ + k̂x on the master-side tool state, clamped to the device. With
        // zero delay (paper 001 section 5.3) the master-side virtual tool is where the slave's is.
        const auto rf = estimation::render_contact_force(th[j], phi_master, sc.render.force_scale, device_peak_N);
        prev.m[j].f_render_N = rf.device_N / sc.render.force_scale;
        prev.m[j].render_clamped = rf.clamped;
      }
      prev.affrls_lambda = affrls.state().lambda;
      prev.affrls_detected = affrls.state().detected;
      row.f_true_filt_N = f_true_filt;  // this row's; prev already holds its own (same lag as c)
    }
    if (have_prev) run.rows.push_back(prev);
    prev = row;
    have_prev = true;
  }
  run.truth_model_rms_N = n_model ? std::sqrt(sum_sq_model / n_model) : 0.0;
  run.affrls_change_events = affrls.state().change_events;
  run.ewrls_guard_steps = ewrls.state().guard_steps;
  run.affrls_guard_steps = affrls.state().rls.guard_steps;
  run.bsls_held_solves = bsls.state().held_solves;
  run.estimator_updates = ewrls.state().updates;
  compute_metrics(sc, run);
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return run;
}

Json metrics_json(const ContactScenario& sc, const ContactRun& run) {
  const auto vec = [](const Vec3& v) { return Json(Json::Array{Json(v[0]), Json(v[1]), Json(v[2])}); };
  const auto opt = [](double s) { return s < 0 ? Json() : Json(s); };
  Json j = Json::object();
  j["scenario"] = sc.name;
  j["seed"] = sc.seed;
  j["duration_s"] = sc.duration_s;
  j["estimator_rate_hz"] = sc.estimators.rate_hz;
  j["contact_onset_s"] = opt(run.onset_s);
  j["true_touch_s"] = opt(run.true_touch_s);
  j["max_penetration_m"] = run.max_penetration_m;
  j["truth_model_rms_N"] = run.truth_model_rms_N;
  j["affrls_change_events"] = run.affrls_change_events;
  j["estimator_updates"] = run.estimator_updates;
  j["ewrls_guard_steps"] = run.ewrls_guard_steps;
  j["affrls_guard_steps"] = run.affrls_guard_steps;
  j["bsls_held_solves"] = run.bsls_held_solves;
  Json events = Json::array();
  for (const auto& e : sc.events) {
    Json ev = Json::object();
    ev["t_s"] = e.t_s;
    if (std::isfinite(e.mass_kg)) ev["mass_kg"] = e.mass_kg;
    if (std::isfinite(e.damping_Ns_per_m)) ev["damping_Ns_per_m"] = e.damping_Ns_per_m;
    if (std::isfinite(e.stiffness_N_per_m)) ev["stiffness_N_per_m"] = e.stiffness_N_per_m;
    events.push_back(ev);
  }
  j["events"] = events;
  Json methods = Json::object();
  for (int m = 0; m < kMethods; ++m) {
    const MethodMetrics& mm = run.metrics[m];
    Json o = Json::object();
    o["force_rms_error_N"] = mm.rms_error_N;
    o["force_max_error_N"] = mm.max_error_N;
    o["render_rms_error_N"] = mm.render_rms_error_N;
    o["render_max_error_N"] = mm.render_max_error_N;
    o["render_clamped_fraction"] = mm.render_clamped_fraction;
    Json segs = Json::array();
    for (const auto& s : mm.segments) {
      Json so = Json::object();
      so["t_start_s"] = s.t_start_s;
      so["t_end_s"] = s.t_end_s;
      so["theta_true"] = vec(s.theta_true);
      so["force_rms_error_N"] = s.rms_error_N;
      so["force_max_error_N"] = s.max_error_N;
      so["convergence_s"] = opt(s.convergence_s);
      so["param_rel_error_second_half"] = vec(s.param_rel_error);
      segs.push_back(so);
    }
    o["segments"] = segs;
    methods[kMethodNames[m]] = o;
  }
  j["methods"] = methods;
  j["wall_s"] = run.wall_s;
  return j;
}

std::string estimates_csv(const ContactRun& run) {
  std::ostringstream o;
  o << "t_s,in_contact,x_true_m,xd_true_m_per_s,xdd_true_m_per_s2,f_true_N,f_true_filt_N,x_meas_m,f_meas_N,"
       "xdd_filt_m_per_s2,xd_filt_m_per_s,x_filt_m,f_filt_N,m_true_kg,b_true_Ns_per_m,k_true_N_per_m,penetration_m";
  for (const char* name : kMethodNames)
    o << ',' << name << "_f_pred_N," << name << "_m_kg," << name << "_b_Ns_per_m," << name << "_k_N_per_m," << name << "_f_render_N";
  o << ",affrls_lambda,affrls_detected\n";
  const auto w = [&](double v) { o << ',' << format_double(v); };
  for (const Row& r : run.rows) {
    o << format_double(r.t_s) << ',' << (r.in_contact ? 1 : 0);
    w(r.x_true_m); w(r.xd_true_m_per_s); w(r.xdd_true_m_per_s2); w(r.f_true_N); w(r.f_true_filt_N);
    w(r.x_meas_m); w(r.f_meas_N); w(r.phi[0]); w(r.phi[1]); w(r.phi[2]); w(r.f_filt_N);
    w(r.theta_true[0]); w(r.theta_true[1]); w(r.theta_true[2]); w(r.penetration_m);
    for (const auto& ms : r.m) {
      w(ms.f_pred_N); w(ms.theta[0]); w(ms.theta[1]); w(ms.theta[2]); w(ms.f_render_N);
    }
    w(r.affrls_lambda);
    o << ',' << (r.affrls_detected ? 1 : 0) << '\n';
  }
  return o.str();
}

}  // namespace pcavr::contact
