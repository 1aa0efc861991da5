#pragma once

#include <cmath>
#include <numbers>

namespace evocpg::qea {

// A Q-bit is stored as one angle theta with alpha = cos(theta), beta = sin(theta): the pair is
// normalised by construction, so rotations cannot drift off the unit circle.
inline constexpr double kInitialQbitAngle = std::numbers::pi / 4.0;  // alpha = beta = 1/sqrt(2)

// |beta|^2, the probability that observing the Q-bit gives 1.
inline double probability_of_one(double theta) {
  const double beta = std::sin(theta);
  return beta * beta;
}

inline double probability_of(bool bit, double theta) {
  const double amplitude = bit ? std::sin(theta) : std::cos(theta);
  return amplitude * amplitude;
}

}  // namespace evocpg::qea
