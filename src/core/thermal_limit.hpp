#pragma once
// The force a haptic device may render now, from its thermal state: the running mean (or RMS) of
// the rendered force, N. A device rated `peak_N` for short pulses and `continuous_N` on average
// renders the peak while the level stays below 80 % of the continuous rating, the continuous
// rating once the level reaches it, and linearly between. The limit follows the slow thermal state
// instead of switching at a threshold, so it cannot chatter between the two ratings tick by tick;
// under a sustained demand the level settles at the continuous rating.
#include <algorithm>

namespace pcavr {

inline double thermal_force_limit_N(double peak_N, double continuous_N, double level_N) {
  const double knee_N = 0.8 * continuous_N;
  if (!(level_N > knee_N)) return peak_N;
  if (level_N >= continuous_N || !(continuous_N > knee_N)) return std::min(peak_N, continuous_N);
  return peak_N + (continuous_N - peak_N) * (level_N - knee_N) / (continuous_N - knee_N);
}

}  // namespace pcavr
