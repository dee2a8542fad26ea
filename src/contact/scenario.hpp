#pragma once
// A contact scenario (config/contact/contact_*.yaml): the MDS plate's parameters and their
// abrupt changes, the scripted pressing motion, the measurement model, the three estimators and
// the master-side rendering. Every field has a default; unknown keys and out-of-range values are
// InputErrors naming file, line and key.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "estimation/affrls.hpp"
#include "estimation/bsls.hpp"
#include "estimation/ewrls.hpp"

namespace pcavr::contact {

inline constexpr double kUnchanged = std::numeric_limits<double>::quiet_NaN();

struct PlateSettings {
  double mass_kg = 1.0;
  double damping_Ns_per_m = 10.0;
  double stiffness_N_per_m = 300.0;

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("mass_kg", mass_kg, "plate mass m (kg)", Range{1e-3, 100.0});
    v("damping_Ns_per_m", damping_Ns_per_m, "joint damping b (N s/m)", Range{0.0, 1e4});
    v("stiffness_N_per_m", stiffness_N_per_m, "joint stiffness k (N/m)", Range{1.0, 1e6});
  }
};

// At t_s, set the listed plate parameters (absent ones stay as they are).
struct ContactEvent {
  double t_s = 0;
  double mass_kg = kUnchanged;
  double damping_Ns_per_m = kUnchanged;
  double stiffness_N_per_m = kUnchanged;

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("t_s", t_s, "event time (s from the start of the run)", Range{0.0, 1e6});
    v("mass_kg", mass_kg, "new plate mass (kg)", Range{1e-3, 100.0});
    v("damping_Ns_per_m", damping_Ns_per_m, "new damping (N s/m)", Range{0.0, 1e4});
    v("stiffness_N_per_m", stiffness_N_per_m, "new stiffness (N/m)", Range{1.0, 1e6});
  }
};

// The scripted press: hold, approach the plate slowly, press to press_depth_m, then a multi-sine
// displacement superposed on the press (faded in over fade_in_s). Depths are of the commanded tool
// centre point below the plate's nominal contact height (m). The approach is slow because the
// displacement reference found at onset (contact/measurement.hpp) is offset by about b·v/k
// (damping force at touch over stiffness): 0.1 mm at 3 mm/s, 10 N s/m, 300 N/m.
struct MotionSettings {
  double hold_s = 0.3;
  double start_gap_m = 0.005;          // commanded start above the contact height
  double approach_speed_m_per_s = 0.003;  // down to the nominal contact height (slow: see below)
  double press_speed_m_per_s = 0.02;      // from there to press_depth_m
  double press_depth_m = 0.012;
  double fade_in_s = 0.5;
  std::vector<double> frequencies_hz{0.7, 1.9, 3.7};
  std::vector<double> amplitudes_m{0.004, 0.002, 0.001};
  std::vector<double> phases_rad{0.0, 1.0, 2.0};

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("hold_s", hold_s, "hold before the approach (s)", Range{0.0, 100.0});
    v("start_gap_m", start_gap_m, "commanded start height above the contact (m)", Range{0.0, 0.05});
    v("approach_speed_m_per_s", approach_speed_m_per_s, "approach speed (m/s)", Range{1e-4, 0.5});
    v("press_speed_m_per_s", press_speed_m_per_s, "press speed beyond the contact height (m/s)", Range{1e-4, 0.5});
    v("press_depth_m", press_depth_m, "commanded press depth below the contact height (m)", Range{0.0, 0.05});
    v("fade_in_s", fade_in_s, "multi-sine fade-in (s)", Range{0.0, 100.0});
    v("frequencies_hz", frequencies_hz, "multi-sine frequencies (Hz)");
    v("amplitudes_m", amplitudes_m, "multi-sine amplitudes (m)");
    v("phases_rad", phases_rad, "multi-sine phases (rad)");
  }
};

// What the slave side measures and how it is conditioned (see contact/measurement.hpp).
struct MeasurementSettings {
  double encoder_counts_per_rev = 524288;  // 19-bit joint encoders
  double ft_noise_N = 0.05;                // white Gaussian noise on each force axis (σ, N)
  double ft_resolution_N = 0.02;           // force quantisation step (N)
  double filter_cutoff_hz = 20.0;          // 2nd-order Butterworth on x and f (same filter)
  double onset_force_N = 1.0;              // contact when f > this ...
  int onset_samples = 5;                   // ... for this many consecutive samples
  double touch_force_N = 0.2;              // x = 0 at the last sample before the first touch with f below this
  int touch_quiet_samples = 300;           // bounces before the onset within this many samples of each other are one contact
  double release_force_N = 0.3;            // contact lost when the filtered force falls below this

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("encoder_counts_per_rev", encoder_counts_per_rev, "joint encoder resolution (counts per revolution)", Range{16, 1e12});
    v("ft_noise_N", ft_noise_N, "F/T sensor noise sigma (N)", Range{0.0, 100.0});
    v("ft_resolution_N", ft_resolution_N, "F/T sensor quantisation (N, 0 = none)", Range{0.0, 10.0});
    v("filter_cutoff_hz", filter_cutoff_hz, "low-pass cutoff for x and f (Hz)", Range{0.1, 400.0});
    v("onset_force_N", onset_force_N, "contact onset threshold (N)", Range{0.0, 1000.0});
    v("onset_samples", onset_samples, "samples above the threshold for onset", Range{1, 1000});
    v("touch_force_N", touch_force_N, "force below which the tool had not touched yet (N)", Range{0.0, 1000.0});
    v("touch_quiet_samples", touch_quiet_samples,
      "samples without a touch that separate two contacts (bounces closer than this are one: x = 0 at the first)",
      Range{1, 1000});
    v("release_force_N", release_force_N, "filtered force below which contact is lost (N)", Range{0.0, 1000.0});
  }
};

struct EstimatorSettings {
  double rate_hz = 1000.0;  // estimator update rate (Hz): 1000 = every 1 kHz sample; lower rates decimate after the filter
  estimation::EwrlsSettings ewrls;
  estimation::BslsSettings bsls;
  estimation::AffrlsSettings affrls;

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("rate_hz", rate_hz, "estimator update rate (Hz), a divisor of the 1 kHz sample rate", Range{1.0, 1000.0});
    v("ewrls", ewrls, "EWRLS baseline");
    v("bsls", bsls, "block-wise sliding LS baseline");
    v("affrls", affrls, "affRLS");
  }
};

// Master side: the contact felt through the device (paper 001: Geomagic Touch).
struct RenderSettings {
  double force_scale = 0.05;     // device force = scale * contact force
  std::string device = "geomagic_touch";  // device preset: its peak force bounds the rendered force

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("force_scale", force_scale, "device force per contact force", Range{1e-6, 1e3});
    v("device", device, "haptic device preset", config::Choices{{"geomagic_touch", "phantom_desktop"}});
  }
};

struct ContactScenario {
  std::string name = "contact";
  std::string scene = "scenes/contact_cell.xml";
  std::string arm = "config/arm_fast.yaml";
  long seed = 1;
  double duration_s = 12.0;
  PlateSettings plate;
  MotionSettings motion;
  MeasurementSettings measurement;
  EstimatorSettings estimators;
  RenderSettings render;
  std::vector<ContactEvent> events;  // loaded from the `events:` list, sorted by time

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("name", name, "scenario name");
    v("scene", scene, "MJCF contact cell");
    v("arm", arm, "arm settings YAML");
    v("seed", seed, "random seed (sensor noise)", Range{0, 1e15});
    v("duration_s", duration_s, "simulated duration (s)", Range{0.01, 3600.0});
    v("plate", plate, "initial MDS parameters");
    v("motion", motion, "scripted pressing motion");
    v("measurement", measurement, "measurement model");
    v("estimators", estimators, "estimators");
    v("render", render, "master-side contact rendering");
  }
  // Cross-field checks (list lengths, rates, estimator settings); throws InputError naming the key.
  void validate(const std::string& file) const;
};

// Loads a scenario file; `overrides` are `key.path=value` assignments applied first (--set).
ContactScenario load_contact_scenario(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace pcavr::contact
