#pragma once
// Freed memory kept in the process for the next allocation, instead of handed back to the kernel.
// A camera frame allocates and frees tens of buffers of 0.3-4 MB (depth, labels, clouds, views).
// glibc maps blocks above a threshold directly and trims the heap's free top. Either way every
// frame faulted in fresh zeroed pages: about a sixth of a live frame's CPU
// (`BM_PipelineFrame/0`). Called first thing by every program (pcavr, the benchmarks). It
// changes no result, only where the memory comes from.
namespace pcavr {

// Sets glibc's mmap threshold to its largest value (32 MiB) and the trim threshold to 1 GiB;
// with PCAVR_NO_HEAP_REUSE in the environment it leaves glibc's defaults (to measure the difference).
void keep_freed_memory_for_reuse();

}  // namespace pcavr
