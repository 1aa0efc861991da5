#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

namespace evocpg {

// std::mt19937_64 is specified to the bit by the standard; the std distributions are not,
// so the conversions to doubles and ranges are written here to stay identical everywhere.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) : engine_(seed) {}

  std::uint64_t next_u64() { return engine_(); }
  // Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Uniform integer in [0, n) without modulo bias; n > 0.
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t x = engine_();
    while (x >= limit) x = engine_();
    return x % n;
  }

  // Standard normal, by Box and Muller from two uniforms (no value is kept for the next
  // call, so the engine is the whole state).
  double normal() {
    const double radius = std::sqrt(-2.0 * std::log1p(-uniform01()));
    return radius * std::cos(2.0 * std::numbers::pi * uniform01());
  }

  std::string save() const {
    std::ostringstream out;
    out << engine_;
    return out.str();
  }
  void load(const std::string& state) {
    std::istringstream in(state);
    in >> engine_;
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace evocpg
