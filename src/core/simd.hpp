#pragma once
// The x86-64 vector instruction-set level this CPU runs, for kernels built once per level (the
// haptics module's implicit-surface kernel, the cloud module's 5x5x5 median). Kernels built for
// different levels must give the same bits; the level only changes the speed.
#include <string>

namespace pcavr {

enum class SimdLevel { kBaseline, kAvx2, kAvx512 };

inline SimdLevel cpu_simd_level() {
#if defined(__x86_64__) || defined(__i386__)
  if (__builtin_cpu_supports("avx512f")) return SimdLevel::kAvx512;
  if (__builtin_cpu_supports("avx2")) return SimdLevel::kAvx2;
#endif
  return SimdLevel::kBaseline;
}

// Of the builds given (nullptr: not built for this target), the fastest this CPU runs.
template <class Fn>
Fn pick_kernel(Fn baseline, Fn avx2, Fn avx512) {
  const SimdLevel level = cpu_simd_level();
  if (level == SimdLevel::kAvx512 && avx512) return avx512;
  if (level >= SimdLevel::kAvx2 && avx2) return avx2;
  return baseline;
}

inline std::string simd_level_name(SimdLevel l) {
  return l == SimdLevel::kAvx512 ? "avx512" : l == SimdLevel::kAvx2 ? "avx2" : "baseline";
}

}  // namespace pcavr
