// The implicit-surface kernel built for AVX512 (CMake adds the flag on x86-64); see surface_kernel.hpp.
#include "haptics/surface_kernel.hpp"

#if defined(__AVX512F__)
#define PCAVR_KERNEL_NS kernel_avx512
#include "haptics/surface_kernel_impl.hpp"

namespace pcavr::haptics::detail {
AccumulateFn accumulate_avx512() { return &kernel_avx512::accumulate; }
}  // namespace pcavr::haptics::detail
#else
namespace pcavr::haptics::detail {
AccumulateFn accumulate_avx512() { return nullptr; }
}  // namespace pcavr::haptics::detail
#endif
