// The implicit-surface kernel for any x86-64 (SSE2); see surface_kernel.hpp.
#include "haptics/surface_kernel.hpp"

#define PCAVR_KERNEL_NS kernel_baseline
#include "haptics/surface_kernel_impl.hpp"

namespace pcavr::haptics::detail {
AccumulateFn accumulate_baseline() { return &kernel_baseline::accumulate; }
}  // namespace pcavr::haptics::detail
