#pragma once
// Kinect v1 depth model applied to a clean rendered depth image (docs/sensor.md, "What each
// stage does", Kinect v1 noise): lateral jitter, axial noise sigma_z(z), disparity quantisation,
// range limits and dropouts at depth edges and grazing incidence. Seeded: the same clean image,
// settings and generator state give the same noisy image.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cloud/rgbd.hpp"
#include "core/rng.hpp"
#include "sensor/kinect_settings.hpp"

namespace pcavr::sensor {

// Axial noise sigma_z(z) = a + b (z - z0)^2 (m) (Nguyen, Izadi & Lovell 2012, eq. for the axial
// noise of the Kinect v1 at incidence up to ~60 deg).
double axial_sigma_m(const KinectNoiseSettings& s, double z_m);

// Depth step of 1/subpixel disparity at depth z: dz = z^2 / (b f subpixel) (m).
double disparity_step_m(const KinectNoiseSettings& s, double z_m);

// Quantises depth to the nearest 1/subpixel disparity step (z = b f / d).
double quantise_depth_m(const KinectNoiseSettings& s, double z_m);

struct NoiseCounts {
  std::size_t valid_in = 0;        // pixels with a clean reading
  std::size_t out_of_range = 0;    // dropped: outside [min_range, max_range]
  std::size_t edge_dropouts = 0;   // dropped at depth discontinuities
  std::size_t grazing_dropouts = 0;  // dropped at grazing incidence
  std::size_t valid_out = 0;
};

// The disparity quantiser runs eight readings at a time in AVX-512 lanes where the CPU has them
// (the same bits as the SSE2 path: test KinectNoise.Avx512LanesGiveTheSameBitsAsSse2). Off: SSE2
// only, for that comparison. Not thread-safe to change while frames are processed.
void set_kinect_noise_wide_lanes(bool on);
bool kinect_noise_wide_lanes();

// Writes the noisy depth into `out` (resized to the clean image). With s.enabled false the output
// is the clean depth with only the range limits applied. `rng` is advanced by one draw (the
// per-pixel noise comes from a fast generator seeded by that draw). `source_pixel` (optional)
// receives per pixel the index of the clean pixel its reading came from (lateral noise), -1 for
// no reading, so ground-truth labels can follow the depth. With threads = 2 the bottom half of
// the rows runs on a second thread; every row has its own stream, so the result is the same.
NoiseCounts apply_kinect_noise(const cloud::DepthImage& clean, const cloud::Intrinsics& K,
                               const KinectNoiseSettings& s, Rng& rng, cloud::DepthImage& out,
                               std::vector<std::int32_t>* source_pixel = nullptr, int threads = 1);

}  // namespace pcavr::sensor
