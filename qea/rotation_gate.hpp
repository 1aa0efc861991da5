#pragma once

namespace evocpg::qea {

// Position in the rotation table of Han & Kim 2002 (Table I): observed bit x, bit b of the
// individual's stored best, c = 1 when the observation is at least as good as that best.
constexpr int rotation_table_index(bool x, bool b, bool c) {
  return (x ? 4 : 0) + (b ? 2 : 0) + (c ? 1 : 0);
}

// The factor s(alpha, beta) that turns a table angle into the actual rotation: +1 in the first
// and third quadrants, -1 in the second and fourth (Han & Kim 2002: "U(delta) in the first and
// third quadrant, U(-delta) otherwise"), so that a positive `delta` always increases |beta|^2.
// At a pole (alpha * beta == 0) see rotation_gate.cpp.
double rotation_sign(double alpha, double beta, double delta);

// Q-gate of Han & Kim 2002 on one Q-bit angle: returns theta + s(alpha, beta) * delta.
// `delta` is in radians; positive moves towards |1>, negative towards |0>.
double apply_rotation_gate(double theta, double delta);

// H-epsilon gate (Han & Kim 2004): moves theta, within its quadrant, to the nearest angle whose
// |alpha|^2 and |beta|^2 both lie in [epsilon, 1 - epsilon]. epsilon in [0, 0.5); 0 is a no-op.
double apply_h_epsilon(double theta, double epsilon);

}  // namespace evocpg::qea
