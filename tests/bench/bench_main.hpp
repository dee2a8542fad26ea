#pragma once
// The benchmarks' main: Google Benchmark's, after the heap set-up pcavr's own main makes
// (core/heap_reuse.hpp), so that their figures are the program's.
#include <benchmark/benchmark.h>

#include "core/heap_reuse.hpp"

#define PCAVR_BENCHMARK_MAIN()                                         \
  int main(int argc, char** argv) {                                   \
    pcavr::keep_freed_memory_for_reuse();                             \
    benchmark::Initialize(&argc, argv);                               \
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1; \
    benchmark::RunSpecifiedBenchmarks();                              \
    benchmark::Shutdown();                                            \
    return 0;                                                         \
  }
