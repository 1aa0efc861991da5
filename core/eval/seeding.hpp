#pragma once

#include <cstdint>

namespace evocpg {

// SplitMix64 finaliser: a bijective 64-bit mix with good avalanche, so nearby inputs give
// unrelated seeds.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// The determinism rule (README, Determinism): the only randomness an evaluation may use is
// seeded from (run seed, generation, candidate index), never from a worker, a thread or a clock.
constexpr std::uint64_t derive_seed(std::uint64_t run_seed, std::uint64_t generation,
                                    std::uint64_t candidate_index) {
  return mix64(mix64(mix64(run_seed) ^ generation) ^ candidate_index);
}

}  // namespace evocpg
