#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace evocpg {

// One optimised quantity, binary-coded with `bits` Q-bits (MSB first):
//   value = min + int(bits) * (max - min) / (2^bits - 1)      (Han's Binary2Double)
// A binary decision (a knapsack item) is min 0, max 1, bits 1.
struct ParameterSpec {
  std::string name;  // a config path such as "cpg.w1", or a benchmark's own name ("x1")
  double min = 0.0;
  double max = 1.0;
  int bits = 16;
};

// A bit string as '0'/'1' characters, MSB first: how checkpoints and run stores write it.
std::string to_bit_text(const std::vector<std::uint8_t>& bits);
// The inverse; throws std::invalid_argument unless `text` is `expected_bits` '0'/'1' characters.
std::vector<std::uint8_t> bits_from_text(const std::string& text, int expected_bits);

struct SearchSpace {
  std::vector<ParameterSpec> parameters;

  // Throws std::invalid_argument naming the first parameter with bits outside [1, 53] or a
  // range that is not finite with min <= max.
  void validate() const;
  int total_bits() const;
  // Decodes a full bit string (total_bits() long) into one value per parameter.
  std::vector<double> decode(const std::vector<std::uint8_t>& bits) const;
};

// Makes an infeasible bit string feasible in place (knapsack). Any randomness it needs comes
// from `seed`, which the optimiser derives from (run seed, generation, candidate index).
using Repair = std::function<void(std::vector<std::uint8_t>& bits, std::uint64_t seed)>;

}  // namespace evocpg
