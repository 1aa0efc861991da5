#include "objectives/dejong.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/eval/random.hpp"

namespace evocpg {

namespace {

// Box-Muller from two uniforms of Rng: written out so the draw only depends on Rng's
// platform-independent bits (and libm's log, sqrt and cos).
double standard_normal(Rng& rng) {
  const double u1 = 1.0 - rng.uniform01();  // (0, 1], keeps log finite
  const double u2 = rng.uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

SearchSpace uniform_space(int variables, double bound, int bits) {
  SearchSpace space;
  for (int v = 1; v <= variables; ++v) {
    // Appending instead of "x" + to_string sidesteps a GCC 12 -Wrestrict false positive.
    std::string name = "x";
    name += std::to_string(v);
    space.parameters.push_back(ParameterSpec{std::move(name), -bound, bound, bits});
  }
  return space;
}

}  // namespace

double dejong_sphere(std::span<const double> x) {
  double value = 0.0;
  for (double xi : x) value += xi * xi;
  return value;
}

double dejong_rosenbrock(std::span<const double> x) {
  if (x.size() != 2) {
    throw std::invalid_argument("De Jong F2 takes 2 variables, got " + std::to_string(x.size()));
  }
  const double valley = x[0] * x[0] - x[1];
  const double offset = 1.0 - x[0];
  return 100.0 * valley * valley + offset * offset;
}

double dejong_step(std::span<const double> x) {
  double value = 6.0 * static_cast<double>(x.size());
  for (double xi : x) value += std::floor(xi);
  return value;
}

double dejong_quartic(std::span<const double> x, bool noise, std::uint64_t noise_seed) {
  double value = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double square = x[i] * x[i];
    value += static_cast<double>(i + 1) * square * square;
  }
  if (noise) {
    Rng rng(noise_seed);
    value += standard_normal(rng);
  }
  return value;
}

double dejong(DeJongFunction function, std::span<const double> x, bool noise,
              std::uint64_t noise_seed) {
  switch (function) {
    case DeJongFunction::kSphere:
      return dejong_sphere(x);
    case DeJongFunction::kRosenbrock:
      return dejong_rosenbrock(x);
    case DeJongFunction::kStep:
      return dejong_step(x);
    case DeJongFunction::kQuartic:
      return dejong_quartic(x, noise, noise_seed);
  }
  throw std::invalid_argument("unknown De Jong function " +
                              std::to_string(static_cast<int>(function)));
}

SearchSpace dejong_search_space(DeJongFunction function) {
  switch (function) {
    case DeJongFunction::kSphere:
      return uniform_space(3, 5.12, 18);
    case DeJongFunction::kRosenbrock:
      return uniform_space(2, 2.048, 25);
    case DeJongFunction::kStep:
      return uniform_space(5, 5.12, 18);
    case DeJongFunction::kQuartic:
      return uniform_space(30, 1.28, 18);
  }
  throw std::invalid_argument("unknown De Jong function " +
                              std::to_string(static_cast<int>(function)));
}

Evaluation DeJongObjective::evaluate(std::span<const double> values, std::uint64_t seed,
                                     const Cancellation&) const {
  return {dejong(function_, values, noise_, seed), EvalStatus::ok, "", {}};
}

double DeJongObjective::failure_fitness() const {
  return HUGE_VAL;
}

}  // namespace evocpg
