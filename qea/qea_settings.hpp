#pragma once

#include <array>
#include <cstdint>

namespace evocpg::qea {

// Parameters of the quantum-inspired evolutionary algorithm (Han & Kim 2002). The defaults are
// the paper's knapsack setting.
struct QeaSettings {
  int population = 10;        // Q-bit individuals
  int observations = 2;       // binary strings observed from each individual per generation
  int max_generations = 100;  // generations after the initial one, as Han's `while (t < MAXGENS)`
  // Rotation angles in multiples of pi, indexed x*4 + b*2 + c (x: observed bit, b: bit of the
  // individual's stored best, c: observation at least as good as that best). A positive entry
  // rotates towards |1>, a negative one towards |0>. Han & Kim 2002, Table I: only
  // theta3 = +0.01 pi and theta5 = -0.01 pi are non-zero.
  std::array<double, 8> rotation_table{0.0, 0.0, 0.01, 0.0, -0.01, 0.0, 0.0, 0.0};
  int local_group_size = 3;  // consecutive individuals sharing their best in local migration
  int local_period = 1;      // generations between local migrations
  int global_period = 100;   // generations between global migrations (takes precedence)
  // 0 disables. Otherwise stop once the mean over individuals of the probability of observing
  // the best solution b, prod_k P(bit k = b_k), reaches gamma (Han's termi_best).
  double gamma = 0.0;
  // 0 disables. Otherwise the H-epsilon gate: after each rotation |alpha|^2 and |beta|^2 are
  // clamped into [eps, 1 - eps] so that no Q-bit loses the ability to observe either value.
  double h_epsilon = 0.0;
  bool minimize = true;
  std::uint64_t seed = 1;

  // Throws std::invalid_argument naming the first field that makes no sense.
  void validate() const;

  friend bool operator==(const QeaSettings&, const QeaSettings&) = default;
};

}  // namespace evocpg::qea
