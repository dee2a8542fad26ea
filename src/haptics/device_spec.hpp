#pragma once
// A haptic device's specification: workspace, force ratings, encoder resolution, servo rate and
// mechanics, with presets of the devices the papers used. The only source of the device's peak
// and continuous force (the device model applies them, op::renderable_force).
//
// Frame: the device frame, metres, origin at the workspace centre (x right, y up, z towards the
// operator, as the Phantom family reports it).
#include <string>

#include "core/config.hpp"
#include "core/math.hpp"

namespace pcavr::haptics {

struct DeviceSpec {
  std::string name = "geomagic_touch";
  Vec3 workspace_m{0.160, 0.120, 0.070};    // full extents of the usable box
  double peak_force_N = 3.3;                // short-term force limit
  double continuous_force_N = 0.88;         // sustained force limit (RMS over thermal_tau_s)
  double thermal_tau_s = 20.0;  // time constant of the RMS (motor heating) estimate: the
                                // peak force lasts about 1.5 s before the continuous limit
  double position_resolution_m = 0.055e-3;  // encoder resolution at the stylus
  double rate_hz = 1000.0;                  // servo rate
  double mass_kg = 0.045;                   // apparent mass at the stylus tip
  double viscous_friction_Ns_per_m = 0.3;
  double coulomb_friction_N = 0.04;
  double wall_stiffness_N_per_m = 2000.0;   // mechanical end stops at the workspace box
  double wall_damping_Ns_per_m = 30.0;      // ... and their damping

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("name", name, "device name");
    v("workspace_m", workspace_m, "workspace box, full extents (m)");
    v("peak_force_N", peak_force_N, "peak force (N)", Range{0.01, 100.0});
    v("continuous_force_N", continuous_force_N, "continuous force (N)", Range{0.01, 100.0});
    v("thermal_tau_s", thermal_tau_s, "RMS window of the continuous limit (s)", Range{0.01, 600.0});
    v("position_resolution_m", position_resolution_m, "encoder resolution (m)", Range{0.0, 0.01});
    v("rate_hz", rate_hz, "servo rate (Hz)", Range{100.0, 10000.0});
    v("mass_kg", mass_kg, "apparent mass (kg)", Range{0.001, 10.0});
    v("viscous_friction_Ns_per_m", viscous_friction_Ns_per_m, "viscous friction (N s/m)", Range{0.0, 100.0});
    v("coulomb_friction_N", coulomb_friction_N, "dry friction (N)", Range{0.0, 10.0});
    v("wall_stiffness_N_per_m", wall_stiffness_N_per_m, "end-stop stiffness (N/m)", Range{1.0, 1e6});
    v("wall_damping_Ns_per_m", wall_damping_Ns_per_m, "end-stop damping (N s/m)", Range{0.0, 1e4});
  }
};

// Presets: "geomagic_touch" (Phantom Omni: 160 x 120 x 70 mm, 3.3 N peak, 0.88 N continuous)
// and "phantom_desktop" (160 x 120 x 120 mm, 7.9 N, 1.75 N). Throws InputError for other names.
DeviceSpec device_preset(const std::string& name);

}  // namespace pcavr::haptics
