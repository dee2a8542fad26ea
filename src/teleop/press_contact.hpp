#pragma once
// The contact of a press task (paper 001): the tool presses the MDS plate of
// scenes/contact_cell.xml. Split as the real system is, with the link between:
//
// - PressSlave (slave side) measures as a real system does (wrist F/T force with noise, encoder
//   displacement; contact/measurement.hpp), detects the onset from the force and identifies
//   m, b, k with affRLS at 1 kHz; what it knows goes to the master as a ContactFeedback.
// - PressMaster (master side) renders, from the latest feedback received, either m̂ẍ + b̂ẋ + k̂x
//   on its own tool state — the HIP's depth below the onset height (paper 001 eq. 14, section 4)
//   — or the measured force itself (press.feedback: force). While in contact this replaces the
//   virtual fixtures' force.
#include <cstdint>
#include <memory>

#include "contact/contact_cell.hpp"
#include "contact/measurement.hpp"
#include "core/rng.hpp"
#include "estimation/affrls.hpp"
#include "teleop/link_messages.hpp"
#include "teleop/scenario.hpp"

namespace pcavr::teleop {

class PressSlave {
 public:
  PressSlave(sim::World& world, const PressSettings& s, std::uint64_t seed, double dt_s);
  // Call after World::begin_step() (contacts and sensors of the current state).
  ContactFeedback step(sim::World& world);
  double f_true_N() const { return f_true_N_; }  // exact tool-plate force (MuJoCo) of the last step, pressing positive
  double onset_s() const { return onset_s_; }
  double lambda() const { return affrls_.state().lambda; }  // affRLS's current forgetting factor
  const contact::ContactCell& cell() const { return *cell_; }

 private:
  PressSettings s_;
  std::unique_ptr<contact::ContactCell> cell_;
  contact::OnsetDetector onset_;
  contact::SignalConditioner conditioner_;
  estimation::Affrls affrls_;
  Rng rng_;
  double dt_s_;
  double t_s_ = 0;
  double onset_s_ = -1;
  double f_true_N_ = 0;
  ContactFeedback fb_;
};

struct PressRender {
  bool rendering = false;               // the feedback says in contact and a force is rendered
  Vec3 f_device_base_N = Vec3::Zero();  // rendered contact force for the device (base frame)
  double f_rendered_N = 0;              // rendered force in contact units (before the device scale)
};

class PressMaster {
 public:
  // `device_peak_force_N`: the rendered force is clamped to the device's peak (its DeviceSpec),
  // in contact units scaled by force_scale.
  PressMaster(const PressSettings& s, double device_peak_force_N, double dt_s);
  // This tick's HIP and the latest feedback received; `f_reflected_base_N` is the force the link
  // returns for direct reflection (the measured force as received, or the wave variables').
  PressRender step(const ContactFeedback& fb, const Vec3& hip_base_m, const Vec3& f_reflected_base_N);

 private:
  PressSettings s_;
  double device_peak_force_N_;
  contact::SignalConditioner conditioner_;
  long onsets_seen_ = 0;
};

}  // namespace pcavr::teleop
