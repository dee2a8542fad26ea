#pragma once
// Master-side contact rendering from the identified MDS parameters (paper 001 section 4: the
// parameters are sent to the master side, which renders the contact force through the device).
#include <algorithm>

#include "estimation/mds.hpp"

namespace pcavr::estimation {

struct RenderedForce {
  double contact_N = 0;  // m̂·ẍ + b̂·ẋ + k̂·x on the master-side tool state (N, contact units)
  double device_N = 0;   // scale·contact_N clamped to ±device_max_N (N, at the device)
  bool clamped = false;
};

// paper 001 eq. (14) with the estimate θ̂ on the master-side tool state φ_master = [ẍ ẋ x], scaled
// to the device and clamped to its force limit.
inline RenderedForce render_contact_force(const Vec3& theta_hat, const Vec3& phi_master, double force_scale,
                                          double device_max_N) {
  RenderedForce r;
  r.contact_N = mds_force_N(theta_hat, phi_master);
  const double dev = force_scale * r.contact_N;
  r.device_N = std::clamp(dev, -device_max_N, device_max_N);
  r.clamped = r.device_N != dev;
  return r;
}

}  // namespace pcavr::estimation
