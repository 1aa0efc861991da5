#pragma once

#include <cstdint>
#include <span>

#include "core/eval/objective.hpp"
#include "core/eval/search_space.hpp"

namespace evocpg {

// De Jong's (1975) test suite F1-F4 as minimisation problems, with the variable counts, ranges
// and bit widths of Han's own QEA harness (18 bits per variable, 25 for F2).
enum class DeJongFunction { kSphere = 1, kRosenbrock = 2, kStep = 3, kQuartic = 4 };

// F1 = sum x_i^2 (3 variables in [-5.12, 5.12]); minimum 0 at x = 0.
double dejong_sphere(std::span<const double> x);
// F2 = 100 (x1^2 - x2)^2 + (1 - x1)^2 (2 variables in [-2.048, 2.048]); minimum 0 at (1, 1).
double dejong_rosenbrock(std::span<const double> x);
// F3 = 6 n + sum floor(x_i) (5 variables in [-5.12, 5.12]). De Jong's step function is
// sum integer(x_i), whose minimum -30 lies on x_i in [-5.12, -5); the 6 n offset (n = 5)
// moves that minimum to 0 so results read as distances from the optimum. floor is used
// because it steps at every integer in both directions; Han's harness (truncation after
// subtracting 1 from negatives) agrees with it everywhere except at negative integers.
double dejong_step(std::span<const double> x);
// F4 = sum i x_i^4 (+ N(0, 1) noise) (30 variables in [-1.28, 1.28]). The noise is one standard
// normal draw from Rng(noise_seed), so a noisy evaluation is still a pure function of its
// arguments; pass derive_seed(run seed, generation, candidate index) as noise_seed.
double dejong_quartic(std::span<const double> x, bool noise, std::uint64_t noise_seed);

double dejong(DeJongFunction function, std::span<const double> x, bool noise = false,
              std::uint64_t noise_seed = 0);

// The search space Han used for the function: names x1..xn, range and bits per variable.
SearchSpace dejong_search_space(DeJongFunction function);

// One of the functions as a minimised objective; F4's noise is drawn from the task's seed.
class DeJongObjective final : public Objective {
 public:
  DeJongObjective(DeJongFunction function, bool noise) : function_(function), noise_(noise) {}

  Evaluation evaluate(std::span<const double> values, std::uint64_t seed,
                      const Cancellation& cancellation) const override;
  double failure_fitness() const override;

 private:
  DeJongFunction function_;
  bool noise_;
};

}  // namespace evocpg
