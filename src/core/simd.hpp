#pragma once
// The x86-64 vector instruction-set level this CPU runs, for kernels built once per level (the
// haptics module's implicit-surface kernel, the cloud module's 5x5x5 median). Kernels built for
// different levels must give the same bits; the level only changes the speed.
#include <string>
#include <utility>
#include <vector>

namespace pcavr {

enum class SimdLevel { kBaseline, kAvx2, kAvx512 };

inline SimdLevel cpu_simd_level() {
#if defined(__x86_64__) || defined(__i386__)
  if (__builtin_cpu_supports("avx512f")) return SimdLevel::kAvx512;
  if (__builtin_cpu_supports("avx2")) return SimdLevel::kAvx2;
#endif
  return SimdLevel::kBaseline;
}

inline std::string simd_level_name(SimdLevel l) {
  return l == SimdLevel::kAvx512 ? "avx512" : l == SimdLevel::kAvx2 ? "avx2" : "baseline";
}

// Of the builds given (nullptr: not built for this target), those this CPU runs, slowest first
// (for tests and benchmarks that compare them).
template <class Fn>
std::vector<std::pair<SimdLevel, Fn>> runnable_kernels(Fn baseline, Fn avx2, Fn avx512) {
  const SimdLevel level = cpu_simd_level();
  std::vector<std::pair<SimdLevel, Fn>> out{{SimdLevel::kBaseline, baseline}};
  if (avx2 && level >= SimdLevel::kAvx2) out.emplace_back(SimdLevel::kAvx2, avx2);
  if (avx512 && level >= SimdLevel::kAvx512) out.emplace_back(SimdLevel::kAvx512, avx512);
  return out;
}

// The fastest of them.
template <class Fn>
Fn pick_kernel(Fn baseline, Fn avx2, Fn avx512) {
  return runnable_kernels(baseline, avx2, avx512).back().second;
}

}  // namespace pcavr
