// The 5x5x5 median's row kernel built for AVX512 (CMake adds the flag on x86-64); see median_kernel.hpp.
#include "cloud/median_kernel.hpp"

#if defined(__AVX512F__)
#define PCAVR_KERNEL_NS median_avx512
#include "cloud/median_kernel_impl.hpp"

namespace pcavr::cloud::detail {
MedianRowFn median_row_avx512() { return &median_avx512::median_row; }
}  // namespace pcavr::cloud::detail
#else
namespace pcavr::cloud::detail {
MedianRowFn median_row_avx512() { return nullptr; }
}  // namespace pcavr::cloud::detail
#endif
