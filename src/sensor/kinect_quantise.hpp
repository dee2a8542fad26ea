#pragma once
// The Kinect noise model's disparity quantiser (kinect_noise.cpp): the scalar reading and the
// AVX-512 build of the loop, the same operations lane by lane, so the same bits.
#include <cstddef>


namespace pcavr::sensor::detail {

// The noise settings the quantiser reads (KinectNoiseSettings; plain here: the AVX-512 file
// must not include Eigen, which rejects -mavx512f without -mfma).
struct QuantiseParams {
  double sigma_z0_m, sigma_a_m, sigma_b_per_m, baseline_m, focal_px, subpixel;
};

// Axial noise and quantisation of one reading: clean depth zk (m), normal deviate gk.
float quantised_noisy_depth(const QuantiseParams& s, double zk, double gk);

// Does readings [0, k) of n, k a multiple of 8; returns k. nullptr when not built for this target.
using QuantiseFn = std::size_t (*)(const QuantiseParams& s, const float* z, const float* g, float* out, std::size_t n);
QuantiseFn quantised_noisy_depths_avx512();

}  // namespace pcavr::sensor::detail
