#include "qea/rotation_gate.hpp"

#include <cmath>

namespace evocpg::qea {

double rotation_sign(double alpha, double beta, double delta) {
  const double product = alpha * beta;
  if (product > 0.0) return 1.0;
  if (product < 0.0) return -1.0;
  // Han's code computes alpha*beta / |alpha*beta|, which is NaN here; a NaN angle would make
  // `u <= beta^2` false forever and silently freeze the bit at 0. At a pole the quadrant is
  // undefined but the intent of the table entry is not: if it pushes towards the pole the bit
  // already sits on, any rotation would overshoot into the next quadrant and lower the very
  // probability the entry asks to raise, so nothing happens. If it pushes towards the other
  // value, both directions raise that probability equally, so the sign is simply +1.
  const bool at_one = alpha == 0.0;  // |beta|^2 == 1
  const bool towards_one = delta > 0.0;
  return at_one == towards_one ? 0.0 : 1.0;
}

double apply_rotation_gate(double theta, double delta) {
  if (delta == 0.0) return theta;
  return theta + rotation_sign(std::cos(theta), std::sin(theta), delta) * delta;
}

double apply_h_epsilon(double theta, double epsilon) {
  if (epsilon <= 0.0) return theta;
  const double alpha = std::cos(theta);
  const double beta = std::sin(theta);
  const double probability_one = beta * beta;
  // Keeping the signs of alpha and beta keeps the quadrant, so the sign rule of the next
  // rotation still points the same way.
  const double alpha_sign = std::signbit(alpha) ? -1.0 : 1.0;
  const double beta_sign = std::signbit(beta) ? -1.0 : 1.0;
  if (probability_one < epsilon) {
    return std::atan2(beta_sign * std::sqrt(epsilon), alpha_sign * std::sqrt(1.0 - epsilon));
  }
  if (probability_one > 1.0 - epsilon) {
    return std::atan2(beta_sign * std::sqrt(1.0 - epsilon), alpha_sign * std::sqrt(epsilon));
  }
  return theta;
}

}  // namespace evocpg::qea
