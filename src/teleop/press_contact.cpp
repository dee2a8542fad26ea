#include "teleop/press_contact.hpp"

#include "estimation/render.hpp"
#include "sim/ft_sensor.hpp"

namespace pcavr::teleop {

PressSlave::PressSlave(sim::World& world, const PressSettings& s, std::uint64_t seed, double dt_s)
    : s_(s),
      cell_(std::make_unique<contact::ContactCell>(world)),
      onset_(s.measurement.onset_force_N, s.measurement.onset_samples, s.measurement.touch_force_N,
             s.measurement.touch_quiet_samples),
      conditioner_(s.measurement.filter_cutoff_hz, 1.0 / dt_s),
      affrls_(s.affrls),
      rng_(make_rng(seed, 0xc0117ac7ull)),
      dt_s_(dt_s) {
  cell_->set_plate(s.plate);
}

ContactFeedback PressSlave::step(sim::World& world) {
  const auto& me = s_.measurement;
  f_true_N_ = cell_->contact_force_down_N();
  const double z_enc = cell_->encoder_tcp_z_m(me.encoder_counts_per_rev);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double f_meas = contact::quantise(sim::wrist_contact_force_base_N(world).z() + me.ft_noise_N * gauss(rng_),
                                          me.ft_resolution_N);
  if (onset_.step(f_meas, z_enc)) {
    onset_s_ = t_s_;
    conditioner_.reset(onset_.z0_m() - z_enc, f_meas);
    ++fb_.onsets;
    fb_.z0_m = onset_.z0_m();
  }
  t_s_ += dt_s_;
  fb_.touching = onset_.in_contact();
  fb_.in_contact = false;
  fb_.f_env_base_N = Vec3::Zero();
  if (!fb_.touching) return fb_;

  // Identify the contact on the conditioned samples (paper 001 eq. 15-18).
  const contact::Conditioned c = conditioner_.step(onset_.z0_m() - z_enc, f_meas);
  fb_.in_contact = c.valid && c.f_N > me.release_force_N;
  if (fb_.in_contact) {
    affrls_.update(c.phi, c.f_N);
    fb_.f_env_base_N = Vec3(0, 0, c.f_N);  // the plate pushes the tool up
  }
  fb_.theta_hat = affrls_.theta();
  return fb_;
}

PressMaster::PressMaster(const PressSettings& s, double device_peak_force_N, double dt_s)
    : s_(s), device_peak_force_N_(device_peak_force_N), conditioner_(s.measurement.filter_cutoff_hz, 1.0 / dt_s) {}

PressRender PressMaster::step(const ContactFeedback& fb, const Vec3& hip, const Vec3& f_reflected_base_N) {
  PressRender out;
  if (fb.onsets != onsets_seen_) {  // a new onset: the master's depth starts at zero there
    onsets_seen_ = fb.onsets;
    conditioner_.reset(fb.z0_m - hip.z(), 0.0);
  }
  if (!fb.touching) return out;
  const contact::Conditioned mstate = conditioner_.step(fb.z0_m - hip.z(), 0.0);
  if (!fb.in_contact) return out;
  out.rendering = true;  // in contact the constraints' force is replaced, by zero if nothing is rendered yet
  switch (s_.feedback) {
    case PressFeedback::kModel: {
      // The same MDS law on the HIP's own depth below the onset height (paper 001 eq. 14).
      if (!mstate.valid || mstate.phi.z() <= 0) return out;
      const auto rf = estimation::render_contact_force(fb.theta_hat, mstate.phi, s_.force_scale, device_peak_force_N_);
      out.f_rendered_N = rf.contact_N;
      out.f_device_base_N = Vec3(0, 0, std::max(0.0, rf.device_N));  // the plate pushes up
      break;
    }
    case PressFeedback::kForce: {
      out.f_rendered_N = f_reflected_base_N.z();
      Vec3 f = s_.force_scale * f_reflected_base_N;
      if (f.norm() > device_peak_force_N_) f *= device_peak_force_N_ / f.norm();
      out.f_device_base_N = f;
      break;
    }
  }
  return out;
}

}  // namespace pcavr::teleop
