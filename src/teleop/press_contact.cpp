#include "teleop/press_contact.hpp"

#include "estimation/render.hpp"
#include "sim/ft_sensor.hpp"

namespace pcavr::teleop {

PressContact::PressContact(sim::World& world, const PressSettings& s, double device_peak_force_N, std::uint64_t seed,
                           double dt_s)
    : s_(s),
      device_peak_force_N_(device_peak_force_N),
      cell_(std::make_unique<contact::ContactCell>(world)),
      onset_(s.measurement.onset_force_N, s.measurement.onset_samples, s.measurement.touch_force_N),
      slave_(s.measurement.filter_cutoff_hz, 1.0 / dt_s),
      master_(s.measurement.filter_cutoff_hz, 1.0 / dt_s),
      affrls_(s.affrls),
      rng_(make_rng(seed, 0xc0117ac7ull)),
      dt_s_(dt_s) {
  cell_->set_plate(s.plate);
}

PressTick PressContact::step(sim::World& world, const Vec3& hip) {
  const auto& me = s_.measurement;
  PressTick out;
  out.f_true_N = cell_->contact_force_down_N();
  const double z_enc = cell_->encoder_tcp_z_m(me.encoder_counts_per_rev);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double f_meas = contact::quantise(sim::wrist_contact_force_base_N(world).z() + me.ft_noise_N * gauss(rng_),
                                          me.ft_resolution_N);
  if (onset_.step(f_meas, z_enc)) {
    onset_s_ = t_s_;
    slave_.reset(onset_.z0_m() - z_enc, f_meas);
    master_.reset(onset_.z0_m() - hip.z(), 0.0);
  }
  t_s_ += dt_s_;
  if (!onset_.in_contact()) return out;

  // Slave side: identify the contact on the conditioned samples (paper 001 eq. 15-18).
  const contact::Conditioned c = slave_.step(onset_.z0_m() - z_enc, f_meas);
  if (c.valid && c.f_N > me.release_force_N) affrls_.update(c.phi, c.f_N);
  out.in_contact = c.valid && c.f_N > me.release_force_N;
  out.theta_hat = affrls_.theta();

  // Master side: the same MDS law on the HIP's own depth below the onset height.
  const contact::Conditioned mstate = master_.step(onset_.z0_m() - hip.z(), 0.0);
  if (out.in_contact && mstate.valid && mstate.phi.z() > 0) {
    const auto rf = estimation::render_contact_force(out.theta_hat, mstate.phi, s_.force_scale, device_peak_force_N_);
    out.f_rendered_N = rf.contact_N;
    out.f_device_base_N = Vec3(0, 0, std::max(0.0, rf.device_N));  // the plate pushes up
  }
  return out;
}

}  // namespace pcavr::teleop
