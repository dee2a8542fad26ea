#pragma once
// Seeded random streams. Every random source in pcavr takes its generator from here, so the same
// seed gives the same run; independent consumers derive their own stream from (seed, stream id)
// instead of sharing one generator, so adding a consumer does not shift the others' numbers.
#include <cstdint>
#include <random>

namespace pcavr {

using Rng = std::mt19937_64;

// SplitMix64 finaliser: decorrelates nearby (seed, stream) pairs.
constexpr std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

inline Rng make_rng(std::uint64_t seed, std::uint64_t stream = 0) {
  return Rng(mix_seed(seed, stream));
}

}  // namespace pcavr
