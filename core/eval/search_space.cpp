#include "core/eval/search_space.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace evocpg {

namespace {

// 53 bits is the widest integer a double holds exactly, so wider genes would decode to
// values that no longer map one-to-one onto bit strings.
constexpr int kMaxBitsPerParameter = 53;

std::string describe(const ParameterSpec& parameter, std::size_t position) {
  return "parameter " + std::to_string(position) + " ('" + parameter.name + "')";
}

}  // namespace

void SearchSpace::validate() const {
  if (parameters.empty()) throw std::invalid_argument("search space has no parameters");
  for (std::size_t p = 0; p < parameters.size(); ++p) {
    const ParameterSpec& parameter = parameters[p];
    if (parameter.bits < 1 || parameter.bits > kMaxBitsPerParameter) {
      throw std::invalid_argument(describe(parameter, p) + ": bits must be in [1, " +
                                  std::to_string(kMaxBitsPerParameter) + "], got " +
                                  std::to_string(parameter.bits));
    }
    if (!std::isfinite(parameter.min) || !std::isfinite(parameter.max) ||
        parameter.min > parameter.max) {
      throw std::invalid_argument(
          describe(parameter, p) + ": range must be finite with min <= max, got [" +
          std::to_string(parameter.min) + ", " + std::to_string(parameter.max) + "]");
    }
  }
}

int SearchSpace::total_bits() const {
  int total = 0;
  for (const ParameterSpec& parameter : parameters) total += parameter.bits;
  return total;
}

std::vector<double> SearchSpace::decode(const std::vector<std::uint8_t>& bits) const {
  validate();
  const int expected = total_bits();
  if (bits.size() != static_cast<std::size_t>(expected)) {
    throw std::invalid_argument("decode: bit string has " + std::to_string(bits.size()) +
                                " bits, the search space needs " + std::to_string(expected));
  }
  std::vector<double> values;
  values.reserve(parameters.size());
  std::size_t position = 0;
  for (const ParameterSpec& parameter : parameters) {
    std::uint64_t integer = 0;
    for (int k = 0; k < parameter.bits; ++k, ++position) {
      if (bits[position] > 1) {
        throw std::invalid_argument("decode: bit " + std::to_string(position) +
                                    " is neither 0 nor 1");
      }
      integer = (integer << 1) | bits[position];  // MSB first, as Han's Binary2Double
    }
    const std::uint64_t top = (std::uint64_t{1} << parameter.bits) - 1;
    // The all-ones string returns max itself: min + top * range / top can round one ulp
    // away from max, which would make the upper bound unreachable.
    if (integer == top) {
      values.push_back(parameter.max);
    } else {
      values.push_back(parameter.min + static_cast<double>(integer) *
                                           (parameter.max - parameter.min) /
                                           static_cast<double>(top));
    }
  }
  return values;
}

std::vector<std::uint8_t> bits_from_text(const std::string& text, int expected_bits) {
  if (text.size() != static_cast<std::size_t>(expected_bits)) {
    throw std::invalid_argument("bit string of length " + std::to_string(text.size()) +
                                ", expected " + std::to_string(expected_bits));
  }
  std::vector<std::uint8_t> bits(text.size());
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (text[k] != '0' && text[k] != '1') {
      throw std::invalid_argument("bit string contains '" + std::string(1, text[k]) + "'");
    }
    bits[k] = text[k] == '1' ? 1 : 0;
  }
  return bits;
}

std::string to_bit_text(const std::vector<std::uint8_t>& bits) {
  std::string text(bits.size(), '0');
  for (std::size_t i = 0; i < bits.size(); ++i) text[i] = bits[i] ? '1' : '0';
  return text;
}

}  // namespace evocpg
