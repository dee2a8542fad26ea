#pragma once
// Internal to the haptics module: the kernel that adds runs of points to implicit-surface lane
// sums (paper 000 eq. 3-7), built once per x86-64 instruction-set level (kernel_*.cpp) and
// picked at run time. Every build gives bit-identical sums (see surface_kernel_impl.hpp), so the
// choice changes only the speed. SurfaceAccumulator in implicit_surface.hpp is the public entry.
//
// The kernel files see no Eigen or other inline library code: an inline function instantiated
// with AVX instructions could be the copy the linker keeps for everybody.
#include <cstddef>
#include <cstdint>

namespace pcavr::haptics::detail {

inline constexpr int kSurfaceLanes = 16;

// Lane-wise partial sums: W, W (p - q) (metres, relative to the query point q; terms in float,
// sums in double), the points
// counted and their bounds (cloud frame, metres). Lane l of a run gets its points l, l + 16, ...
struct alignas(64) SurfaceLanes {
  double w[kSurfaceLanes], x[kSurfaceLanes], y[kSurfaceLanes], z[kSurfaceLanes];       // precise sums
  float fw[kSurfaceLanes], fx[kSurfaceLanes], fy[kSurfaceLanes], fz[kSurfaceLanes];    // float sums
  float lo[3][kSurfaceLanes], hi[3][kSurfaceLanes];
  std::int32_t n[kSurfaceLanes];
};

// Adds the points x/y/z[0..n) about q (metres, cloud frame) for influence radius 1 / inv_R to
// the lanes; with `filter`, only those cloud::within_radius() accepts for squared radius r2_m2.
// `precise` sums every term in double (w, x, y, z); otherwise in float (fw, fx, fy, fz).
using AccumulateFn = void (*)(SurfaceLanes& lanes, const float q_m[3], float inv_R_per_m, bool filter, float r2_m2, bool precise,
                              const float* x_m, const float* y_m, const float* z_m, std::size_t n);

AccumulateFn accumulate_baseline();
AccumulateFn accumulate_avx2();    // nullptr when not built for this target
AccumulateFn accumulate_avx512();  // nullptr when not built for this target

}  // namespace pcavr::haptics::detail
