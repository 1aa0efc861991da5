#pragma once

#include <Eigen/Core>

#include "cpg/matsuoka.hpp"

namespace evocpg::cpg {

// The eight-neuron CPG without feed, reduced to four neurons. Table I is symmetric between
// the halves (neurons 1-4 and 5-8: w_{i+4,j+4} = w_ij and w_{i+4,j} = w_{i,j+4}) and so is
// Table II, so without feed neuron i + 4 follows neuron i exactly and eqs 1-3 reduce to the
// four neurons of one half, the other half's weights folded onto them: w_ij + w_{i,j+4}.
// f1 (eq 23) integrates this network: a quarter of the weight products and half the state
// of the full one. Its coefficients are those of eqs 1-2 divided by tau (or tau') once, so a
// step multiplies where the eight-neuron integrator divides.
struct FreeRunningHalf {
  Eigen::Matrix4d weights_over_tau = Eigen::Matrix4d::Zero();  // folded w_ij / tau, zero-based
  double beta_over_tau = 0.0;                                  // 1/s
  double u0_over_tau = 0.0;                                    // 1/s
  double inverse_tau = 0.0;                                    // 1/s
  double inverse_tau_adapt = 0.0;                              // 1/s, 1 / tau'
};

struct FreeRunningHalfState {
  Eigen::Array4d u = Eigen::Array4d::Zero();
  Eigen::Array4d v = Eigen::Array4d::Zero();
};

FreeRunningHalf make_free_running_half(const MatsuokaParams& params);
FreeRunningHalfState table_ii_half_state();  // neurons 1-4 of Table II

// Eq 3: y_i = max(0, u_i).
Eigen::Array4d outputs(const FreeRunningHalfState& state);

// One classical RK4 step of eqs 1-2 (feed 0) over dt seconds; eq 3 inside.
FreeRunningHalfState rk4_step(const FreeRunningHalf& network, const FreeRunningHalfState& state,
                              double dt);

}  // namespace evocpg::cpg
