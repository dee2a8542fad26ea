#include "haptics/device_spec.hpp"

#include "core/error.hpp"

namespace pcavr::haptics {

DeviceSpec device_preset(const std::string& name) {
  DeviceSpec s;
  if (name == "geomagic_touch") return s;
  if (name == "phantom_desktop") {
    s.name = name;
    s.workspace_m = Vec3(0.160, 0.120, 0.120);
    s.peak_force_N = 7.9;
    s.continuous_force_N = 1.75;
    s.position_resolution_m = 0.023e-3;
    s.mass_kg = 0.075;
    return s;
  }
  throw InputError("unknown device preset '" + name + "' (expected geomagic_touch or phantom_desktop)");
}

}  // namespace pcavr::haptics
