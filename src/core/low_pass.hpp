#pragma once
// First-order low-pass filters of the loop, one helper for all: y += g (x - y) each sample, with
// the forward-Euler gain g = dt / tau, clipped at 1 so that tau <= dt passes the input through.
#include <algorithm>

namespace pcavr {

inline double low_pass_gain(double dt_s, double tau_s) { return tau_s > 0 ? std::min(1.0, dt_s / tau_s) : 1.0; }

// One step of `y` towards `x` with gain `g` (low_pass_gain()).
template <class T>
T low_pass_step(const T& y, const T& x, double g) {
  return y + g * (x - y);
}

}  // namespace pcavr
