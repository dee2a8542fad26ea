// The 5x5x5 median's row kernel for any target (SSE2 on x86-64); see median_kernel.hpp.
#include "cloud/median_kernel.hpp"

#define PCAVR_KERNEL_NS median_baseline
#include "cloud/median_kernel_impl.hpp"

namespace pcavr::cloud::detail {
MedianRowFn median_row_baseline() { return &median_baseline::median_row; }
}  // namespace pcavr::cloud::detail
