#pragma once
// Internal to the cloud module: the per-point passes of the voxel index's build (the cloud's
// bounds, the cell keys, and the boxes of the sorted runs), built once per x86-64 instruction-set
// level (index_pass_*.cpp) and picked at run time. Only exact operations (compare, min, max, one
// subtract and one multiply per coordinate, truncation), so every build gives the same keys and
// bounds as the others.
#include <cstddef>
#include <cstdint>

namespace pcavr::cloud::detail {

// A cell key packs the cell's three coordinates (each 0 .. 2^21 - 1) as x << 42 | y << 21 | z.
inline constexpr int kKeyBits = 21;
inline constexpr long kMaxCellCoord = (1L << kKeyBits) - 1;
inline constexpr std::uint64_t pack_cell(std::uint64_t ix, std::uint64_t iy, std::uint64_t iz) {
  return ix << (2 * kKeyBits) | iy << kKeyBits | iz;
}
// The key of a point that is not indexed (a coordinate not finite, or its slot >= slot_limit,
// the index's kMaxSlots).
inline constexpr std::uint64_t kNoKey = ~0ull;

// Bounds of the finite points (all three coordinates finite), how many there are, and the largest
// slot below slot_limit among them (0 if none).
struct CloudBounds {
  float lo[3], hi[3];
  std::size_t finite;
  int max_slot;
};

// p: n points as x, y, z floats (m); slot: n slots, or nullptr for all 0.
using BoundsFn = void (*)(const float* p, const std::uint8_t* slot, int slot_limit, std::size_t n, CloudBounds& b);
// key[i] = the cell of point i, floor((p - origin) * inv_cell) per axis clamped to 0 .. 2^21 - 1,
// for the indexed points; kNoKey for the others. Bit i of the bitsets (ceil(n / 64) words each):
// cont, point i is indexed and so is point i - 1, with the same key and slot (never for i = 0);
// start, point i is indexed and does not continue.
using KeysFn = void (*)(const float* p, const std::uint8_t* slot, int slot_limit, std::size_t n, const float* origin_m, float inv_cell,
                        std::uint64_t* key, std::uint64_t* start, std::uint64_t* cont);

// Consecutive input points [begin, begin + size) of one run.
struct RunSegment {
  std::uint32_t begin, size, run;
};
// The counting sort's scatter: for each segment in order, its points' x, y, z and input index go
// to positions fill[run], fill[run] + 1, ... of xyz[0..2] and index, and fill[run] += size.
// p: the n input points.
using ScatterFn = void (*)(const float* p, std::size_t n, const RunSegment* segment, std::size_t segments, std::uint32_t* fill,
                           float* const xyz[3], std::uint32_t* index);

// Points per box group: a multiple of the implicit-surface kernel's 16 lanes.
inline constexpr std::uint32_t kBoxGroup = 16;
// For every non-empty run r, points [run_begin[r], run_begin[r + 1]) of the sorted x, y, z arrays:
// the bounds of each of its aligned groups of kBoxGroup points (group group_begin[r] + j of
// group_lo[k] and group_hi[k], axis k), and of the run (run_box[6 r ...]: lo x, y, z, hi x, y, z).
// Empty runs are left as they were.
using BoxesFn = void (*)(const float* const xyz[3], const std::uint32_t* run_begin, const std::uint32_t* group_begin,
                         std::size_t runs, float* const group_lo[3], float* const group_hi[3], float* run_box);

// One build's passes. False when not built for this target, so a build list goes through
// runnable_kernels() and pick_kernel() (core/simd.hpp) as a single kernel function does.
struct IndexPassFns {
  BoundsFn bounds;
  KeysFn keys;
  ScatterFn scatter;
  BoxesFn boxes;
  explicit operator bool() const { return keys != nullptr; }
};

IndexPassFns index_pass_baseline();
IndexPassFns index_pass_avx2();    // all nullptr when not built for this target
IndexPassFns index_pass_avx512();  // all nullptr when not built for this target

}  // namespace pcavr::cloud::detail
