#include "core/heap_reuse.hpp"

#include <cstdlib>

#include <malloc.h>

namespace pcavr {

void keep_freed_memory_for_reuse() {
  if (std::getenv("PCAVR_NO_HEAP_REUSE")) return;  // glibc's defaults, for A/B measurements
  // Setting either value also stops glibc's own adjustment of the mmap threshold, which alone
  // keeps blocks up to the largest freed so far: both are set, or a frame is slower than without.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
}

}  // namespace pcavr
