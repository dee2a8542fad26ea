#pragma once
// The contact side of a press task (paper 001): the tool presses the MDS plate of
// scenes/contact_cell.xml. The slave side measures as a real system does (wrist F/T force with
// noise, encoder displacement; contact/measurement.hpp), detects the onset from the force and
// identifies m, b, k with affRLS at 1 kHz; the master side renders m̂ẍ + b̂ẋ + k̂x on its own
// tool state — the HIP's depth below the onset height — through the device (paper 001 eq. 14,
// section 4). While in contact this replaces the virtual fixtures' force.
#include <memory>

#include "contact/contact_cell.hpp"
#include "contact/measurement.hpp"
#include "core/rng.hpp"
#include "estimation/affrls.hpp"
#include "teleop/scenario.hpp"

namespace pcavr::teleop {

struct PressTick {
  bool in_contact = false;        // onset detected and the filtered force above release
  Vec3 f_device_base_N = Vec3::Zero();  // rendered contact force for the device (base frame)
  double f_true_N = 0;            // exact tool-plate force (MuJoCo), pressing positive
  double f_rendered_N = 0;        // rendered force in contact units (before the device scale)
  Vec3 theta_hat = Vec3::Zero();  // [m b k] of affRLS
};

class PressContact {
 public:
  // `device_peak_force_N`: the rendered contact force is clamped to the device's peak (its
  // DeviceSpec), in contact units scaled by force_scale.
  PressContact(sim::World& world, const PressSettings& s, double device_peak_force_N, std::uint64_t seed, double dt_s);
  // Call after World::begin_step() (contacts and sensors of the current state), with this
  // tick's HIP; `z_enc` from the encoders is read inside.
  PressTick step(sim::World& world, const Vec3& hip_base_m);
  double onset_s() const { return onset_s_; }
  const contact::ContactCell& cell() const { return *cell_; }

 private:
  PressSettings s_;
  double device_peak_force_N_;
  std::unique_ptr<contact::ContactCell> cell_;
  contact::OnsetDetector onset_;
  contact::SignalConditioner slave_, master_;
  estimation::Affrls affrls_;
  Rng rng_;
  double dt_s_;
  double t_s_ = 0;
  double onset_s_ = -1;
};

}  // namespace pcavr::teleop
