#pragma once
// (c) A simulated human operator who sees the scene and uses what it feels.
//
// Perception. It sees the displayed point cloud (the one the constraints use), each object
// misjudged by its own shift, larger in depth along its line of sight than across it
// (perceived_space.hpp), and the virtual robot's end effector one reaction delay late.
// Planning. It routes its reach around the obstacles it perceives (route_planner.hpp), aiming
// above the perceived target and then down onto it.
// Speed. Along the route its speed follows Fitts' law for the whole reach and, where the
// corridor it perceives narrows, the steering law (motor_laws.hpp); the corridor it allows
// itself is the perceived clearance less a caution margin proportional to how unsure it is of
// its position relative to the scene. Each movement ends with signal-dependent noise.
// Touch. A felt force is a cue (Ernst & Banks 2002): one pulling towards where it believes the
// target is gives the target's bearing, which it fuses with its visual estimate; any other force
// tells it that a surface is near, which sharpens its estimate of its clearance. The hand is a
// mass-spring-damper about the intended stylus position, so a force moves the hand before the
// operator reacts to it.
// Done means done. It keeps correcting (optimised submovements, Meyer et al. 1988) until it sees
// the end effector within the task's tolerance of the target -- touching the yellow target
// removes its depth doubt -- for its dwell, and resumes if it later sees otherwise.
// It never reads the true obstacle geometry or whether constraints are on.
#include <array>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/rng.hpp"
#include "operator/mapping.hpp"
#include "operator/operator.hpp"
#include "operator/perceived_space.hpp"

namespace pcavr::op {

// The free parameters, fitted to unassisted trials only (pcavr study calibrate
// config/study/calibrate.yaml); the defaults are that fit, config/study/operator_fit.yaml holds
// the same values (a test holds them equal). The rest of the profile is from the literature.
struct OperatorFit {
  double caution_gain = 8.1;      // caution margin = this x the sd of its position relative to the scene
  double depth_sd_scale = 2.54;   // multiplies the profile's visual depth misjudgement
  double width_fraction = 0.012;  // narrowest corridor it steers through, as a fraction of the free width it sees

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("caution_gain", caution_gain, "caution margin in sds of position uncertainty", Range{0.0, 20.0});
    v("depth_sd_scale", depth_sd_scale, "scale of the visual depth misjudgement", Range{0.05, 20.0});
    v("width_fraction", width_fraction, "narrowest corridor steered through, fraction of the free width", Range{1e-4, 1.0});
  }
};

struct OperatorProfile {
  std::string name = "experienced";
  // Reaction and pointing. Visual reaction time of a corrective submovement, 150-250 ms
  // (Carlton 1981; Keele & Posner 1968). Fitts' law for a stylus: MacKenzie, Sellen & Buxton
  // (1991) report a slope of about 0.2 s/bit on a tablet; experienced operators of a
  // desktop haptic device are nearer 0.1-0.15 s/bit.
  double reaction_delay_s = 0.18;
  double fitts_a_s = 0.20;
  double fitts_b_s_per_bit = 0.12;
  // Steering (Accot & Zhai 1997): T = a + b A/W; b of the order of 0.05-0.1 s for a stylus.
  double steering_b_s = 0.06;
  // Visual localisation, in depth along the line of sight and across it (van Beers et al. 1999:
  // depth sd several times the azimuthal sd; a monocular screen makes depth worse).
  double depth_error_sd_m = 0.020;
  double lateral_error_sd_m = 0.006;
  double weber_fraction = 0.07;        // sd of a judged distance to the target, relative to it (across the line of sight)
  double depth_weber_ratio = 2.0;      // ... along it, this many times more (van Beers et al. 1999)
  double correction_gain = 0.95;       // fraction of the perceived error a correction removes
  // Signal-dependent motor noise (Harris & Wolpert 1998): endpoint sd = k x mean speed. k = 0.01 s
  // gives 2 mm sd for a 20 cm reach in 1 s, the order of stylus endpoint scatter (W_e = 4.133 sd).
  double motor_noise_s = 0.01;
  // Touch. Hand position sense sd about 1 cm (van Beers et al. 1998: 6-11 mm proprioceptive sd);
  // a force at the device is noticed above about 0.05 N (force detection thresholds of the hand
  // on a stylus are a few tens of mN, Tan et al. 1994 report JNDs of 5-10 % of the force).
  double haptic_sd_m = 0.008;
  double force_threshold_N = 0.05;
  double cue_memory_s = 1.0;           // a felt cue informs the estimate this long after it stops
  // Hand impedance about the intended stylus position. Hajian & Howe (1997): finger stiffness
  // 200-400 N/m, damping 1.5-5 N s/m; Tsuji et al. (1995): arm damping 5-20 N s/m. A pen grip lies
  // between; mass of the hand moving with the stylus a few hundred grams.
  double hand_stiffness_N_per_m = 350;
  double hand_damping_Ns_per_m = 6.0;
  double hand_mass_kg = 0.35;
  double tremor_force_N = 0.06;        // physiological tremor 8-12 Hz (about 0.2 mm at the stylus)
  double tremor_min_hz = 8.0;
  double tremor_max_hz = 12.0;
  double approach_height_m = 0.05;     // it comes down onto the target from this high above it
  double lift_m = 0.08;                // how far it lifts (world z) when it sees no progress
  double dwell_s = 0.3;                // it stops once it has seen the effector at the target this long
  OperatorFit fit;

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("name", name, "profile name");
    v("reaction_delay_s", reaction_delay_s, "visual reaction delay (s)", Range{0.0, 2.0});
    v("fitts_a_s", fitts_a_s, "Fitts intercept (s)", Range{0.0, 5.0});
    v("fitts_b_s_per_bit", fitts_b_s_per_bit, "Fitts slope (s/bit)", Range{0.0, 5.0});
    v("steering_b_s", steering_b_s, "steering-law slope (s)", Range{1e-3, 5.0});
    v("depth_error_sd_m", depth_error_sd_m, "visual depth misjudgement sd (m)", Range{0.0, 1.0});
    v("lateral_error_sd_m", lateral_error_sd_m, "visual lateral misjudgement sd (m)", Range{0.0, 1.0});
    v("weber_fraction", weber_fraction, "relative noise of perceived errors", Range{0.0, 2.0});
    v("depth_weber_ratio", depth_weber_ratio, "depth over lateral relative noise", Range{1.0, 10.0});
    v("correction_gain", correction_gain, "fraction of error corrected", Range{0.05, 1.5});
    v("motor_noise_s", motor_noise_s, "endpoint sd per unit mean speed (s)", Range{0.0, 1.0});
    v("haptic_sd_m", haptic_sd_m, "haptic position cue sd (m)", Range{1e-4, 1.0});
    v("force_threshold_N", force_threshold_N, "force noticed above (N)", Range{0.0, 10.0});
    v("cue_memory_s", cue_memory_s, "how long a felt cue informs (s)", Range{0.0, 60.0});
    v("hand_stiffness_N_per_m", hand_stiffness_N_per_m, "hand stiffness (N/m)", Range{1.0, 1e5});
    v("hand_damping_Ns_per_m", hand_damping_Ns_per_m, "hand damping (N s/m)", Range{0.0, 1e3});
    v("hand_mass_kg", hand_mass_kg, "hand mass (kg)", Range{0.0, 10.0});
    v("tremor_force_N", tremor_force_N, "tremor amplitude (N)", Range{0.0, 10.0});
    v("tremor_min_hz", tremor_min_hz, "tremor band low (Hz)", Range{0.1, 100.0});
    v("tremor_max_hz", tremor_max_hz, "tremor band high (Hz)", Range{0.1, 100.0});
    v("approach_height_m", approach_height_m, "approach from above the target (m)", Range{0.0, 0.5});
    v("lift_m", lift_m, "lift when stuck (m)", Range{0.0, 1.0});
    v("dwell_s", dwell_s, "hold time before done (s)", Range{0.0, 10.0});
    v("fit", fit, "parameters fitted to unassisted trials");
  }
};

// "experienced" or "novice" with the given fit; throws InputError for other names.
OperatorProfile operator_profile(const std::string& name, const OperatorFit& fit = {});

class SimulatedOperator : public Operator {
 public:
  // `view_dir_base` is the operator's line of sight in the base frame (the display camera's
  // forward axis); `dt_s` the haptic period; `tolerance_m` the task's success tolerance.
  SimulatedOperator(const OperatorProfile& profile, const MasterSlaveMapping& mapping, const Vec3& view_dir_base,
                    std::uint64_t seed, double dt_s, double tolerance_m = 0.02);

  OperatorAction act(const OperatorView& view) override;
  std::string kind() const override { return "simulated"; }

  int submovements() const { return submovements_; }
  double hand_effort_Ns() const { return effort_Ns_; }  // integral of |hand force| over time
  const Vec3& perceived_target_base_m() const { return target_est_; }
  const std::vector<Vec3>& route_base_m() const { return route_; }
  double route_done_s() const { return route_done_s_; }  // -1 while it still follows the route

 private:
  struct Submovement {
    double t0_s, duration_s;
    Vec3 delta_device_m;
  };
  void start(const OperatorView& view);
  void plan_reach();  // the route, when the reach starts
  void perceive(const OperatorView& view);
  void plan_correction(double t_s, const Vec3& delta_world_m, double width_m);
  Vec3 route_point(double s_m) const;
  void measure_route();
  void retarget_route();
  void advance_route(double t_s);
  void decide(const OperatorView& view, const Vec3& seen_ree);
  Vec3 intended(double t_s, Vec3* velocity) const;
  double sd_position() const;  // of its position relative to the scene, depth (m)
  double sd_target() const;    // of the target's position relative to it (m)
  Vec3 relative_error(const Vec3& e_m);  // a draw of the misjudgement of a seen offset e

  OperatorProfile p_;
  const MasterSlaveMapping& mapping_;
  PerceptionNoise noise_;
  Rng rng_;
  double dt_s_;
  double tolerance_m_;
  bool started_ = false;
  PerceivedSpace space_;             // the obstacles as it judges them
  PerceivedSpace display_;           // ... and as drawn (whether the tool is seen touching one)
  std::vector<Vec3> target_points_;  // the displayed target cluster (touch cue)
  Vec3 target_visual_ = Vec3::Zero(), target_est_ = Vec3::Zero();
  double tool_radius_m_ = 0.01;
  // The route and how far along it the intended hand is.
  Vec3 start_m_ = Vec3::Zero();      // where the hand was at the first look (base frame, m)
  double route_side_ = 0;           // its seeded preference for passing left or right (RoutePlan::side)
  std::vector<Vec3> route_;
  std::vector<double> route_s_;      // arc length at each via-point
  double tau_ = 0, route_fitts_s_ = 1, route_s_now_ = 0;
  Vec3 route_noise_m_ = Vec3::Zero();  // the route's endpoint error (motor noise), reached with it
  double route_done_s_ = -1;
  Vec3 route_end_est_ = Vec3::Zero();  // the target estimate the route's end was last set to
  double reach_start_s_ = 0;
  double route_speed_m_per_s_ = 0;     // along the route, this tick
  double t_now_ = 0;
  Vec3 origin_device_m_ = Vec3::Zero();
  std::vector<Submovement> moves_;     // corrections; at most a few dozen per trial
  std::vector<Vec3> ree_history_;      // ring buffer of the seen end effector (reaction delay)
  std::size_t history_head_ = 0;
  double next_decision_s_ = 0;
  double last_error_m_ = 1e9;
  int no_progress_ = 0;
  double close_since_s_ = -1;
  bool lifting_ = false;
  double attract_cue_s_ = -1e9, obstacle_cue_s_ = -1e9;  // when a cue was last felt
  Vec3 bearing_ = Vec3::Zero();        // the latest attractive force's direction
  double tremor_hz_ = 10, tremor_phase_ = 0;
  Vec3 tremor_dir_ = Vec3::UnitX();
  int submovements_ = 0;
  double effort_Ns_ = 0;
  bool done_ = false;
};

}  // namespace pcavr::op
