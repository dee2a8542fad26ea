#pragma once
// (c) A simulated human operator that closes the loop through the device.
//
// It intends minimum-jerk reaches (Flash & Hogan 1985) towards where it *perceives* the target
// (a seeded visual depth error along the line of sight, a smaller lateral error), superposes
// corrective submovements after a reaction delay when it sees the end effector miss (Meyer et
// al.'s optimised submovements: each correction is planned from the delayed view of the end
// effector and a noisy, Weber-scaled perception of the remaining error), has physiological
// tremor (8-12 Hz) and a hand impedance: the hand is a mass-spring-damper pulled along the
// intended path and pushed by the device force. When it sees that its corrections make no
// progress it lifts the tool before trying again. Nothing in it reads whether constraints are
// on or where the obstacles are: all it uses is the view a person at the console has.
#include <array>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/rng.hpp"
#include "operator/mapping.hpp"
#include "operator/operator.hpp"

namespace pcavr::op {

struct OperatorProfile {
  std::string name = "experienced";
  double reaction_delay_s = 0.18;      // visual feedback delay before a correction
  double fitts_a_s = 0.20;             // movement time T = a + b log2(1 + D / W) (world metres)
  double fitts_b_s_per_bit = 0.12;
  double fitts_width_m = 0.01;
  double depth_error_sd_m = 0.020;     // absolute depth misjudgement of the target (line of sight)
  double lateral_error_sd_m = 0.006;   // across the line of sight
  double weber_fraction = 0.10;        // noise of a perceived remaining error, relative to its size
  double correction_gain = 0.95;       // fraction of the perceived error a correction removes
  double hand_stiffness_N_per_m = 350; // hand impedance about the intended stylus position
  double hand_damping_Ns_per_m = 6.0;
  double hand_mass_kg = 0.35;
  double tremor_force_N = 0.06;        // tremor amplitude (about 0.2 mm at the stylus)
  double tremor_min_hz = 8.0;
  double tremor_max_hz = 12.0;
  double lift_m = 0.12;                // how far it lifts (world z) when it sees no progress
  double tolerance_m = 0.02;           // it stops correcting once it sees the effector this close
  double dwell_s = 0.3;                // ... for this long

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("name", name, "profile name");
    v("reaction_delay_s", reaction_delay_s, "visual reaction delay (s)", Range{0.0, 2.0});
    v("fitts_a_s", fitts_a_s, "Fitts intercept (s)", Range{0.0, 5.0});
    v("fitts_b_s_per_bit", fitts_b_s_per_bit, "Fitts slope (s/bit)", Range{0.0, 5.0});
    v("fitts_width_m", fitts_width_m, "Fitts target width (m)", Range{1e-4, 1.0});
    v("depth_error_sd_m", depth_error_sd_m, "depth misjudgement sd (m)", Range{0.0, 1.0});
    v("lateral_error_sd_m", lateral_error_sd_m, "lateral misjudgement sd (m)", Range{0.0, 1.0});
    v("weber_fraction", weber_fraction, "relative noise of perceived errors", Range{0.0, 2.0});
    v("correction_gain", correction_gain, "fraction of error corrected", Range{0.05, 1.5});
    v("hand_stiffness_N_per_m", hand_stiffness_N_per_m, "hand stiffness (N/m)", Range{1.0, 1e5});
    v("hand_damping_Ns_per_m", hand_damping_Ns_per_m, "hand damping (N s/m)", Range{0.0, 1e3});
    v("hand_mass_kg", hand_mass_kg, "hand mass (kg)", Range{0.0, 10.0});
    v("tremor_force_N", tremor_force_N, "tremor amplitude (N)", Range{0.0, 10.0});
    v("tremor_min_hz", tremor_min_hz, "tremor band low (Hz)", Range{0.1, 100.0});
    v("tremor_max_hz", tremor_max_hz, "tremor band high (Hz)", Range{0.1, 100.0});
    v("lift_m", lift_m, "lift when stuck (m)", Range{0.0, 1.0});
    v("tolerance_m", tolerance_m, "seen-close-enough distance (m)", Range{0.0, 1.0});
    v("dwell_s", dwell_s, "hold time before done (s)", Range{0.0, 10.0});
  }
};

// "experienced" or "novice"; throws InputError for other names.
OperatorProfile operator_profile(const std::string& name);

class SimulatedOperator : public Operator {
 public:
  // `view_dir_base` is the operator's line of sight in the base frame (the display camera's
  // forward axis); `dt_s` the haptic period.
  SimulatedOperator(const OperatorProfile& profile, const MasterSlaveMapping& mapping, const Vec3& view_dir_base,
                    std::uint64_t seed, double dt_s);

  OperatorAction act(const OperatorView& view) override;
  std::string kind() const override { return "simulated"; }

  int submovements() const { return submovements_; }
  double hand_effort_Ns() const { return effort_Ns_; }  // integral of |hand force| over time
  const Vec3& perceived_target_base_m() const { return perceived_target_; }

 private:
  struct Submovement {
    double t0_s, duration_s;
    Vec3 delta_device_m;
  };
  void plan(double t_s, const Vec3& delta_world_m);
  Vec3 intended(double t_s, Vec3* velocity) const;
  double movement_time(double distance_m) const;

  OperatorProfile p_;
  const MasterSlaveMapping& mapping_;
  Vec3 view_dir_;
  Rng rng_;
  double dt_s_;
  bool started_ = false;
  Vec3 perceived_target_ = Vec3::Zero();
  Vec3 origin_device_m_ = Vec3::Zero();
  std::vector<Submovement> moves_;     // reserved; at most a few dozen per trial
  std::vector<Vec3> ree_history_;      // ring buffer of the seen end effector (reaction delay)
  std::size_t history_head_ = 0;
  std::size_t history_count_ = 0;
  double next_decision_s_ = 0;
  double last_error_m_ = 1e9;
  int no_progress_ = 0;
  double close_since_s_ = -1;
  bool lifting_ = false;
  double tremor_hz_ = 10, tremor_phase_ = 0;
  Vec3 tremor_dir_ = Vec3::UnitX();
  int submovements_ = 0;
  double effort_Ns_ = 0;
  bool done_ = false;
};

}  // namespace pcavr::op
