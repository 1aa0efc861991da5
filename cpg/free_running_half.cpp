#include "cpg/free_running_half.hpp"

namespace evocpg::cpg {
namespace {

constexpr int kHalf = kCpgNeurons / 2;

struct Rates {
  Eigen::Array4d u;
  Eigen::Array4d v;
};

inline Rates rates(const FreeRunningHalf& network, const Eigen::Array4d& u,
                   const Eigen::Array4d& v) {
  const Eigen::Array4d y = u.cwiseMax(0.0);  // eq 3
  Rates rate;
  // eq 1 over tau: du_i/dt = (u0 - u_i - beta v_i - sum_j w_ij y_j) / tau
  rate.u = (network.u0_over_tau - network.inverse_tau * u - network.beta_over_tau * v) -
           (network.weights_over_tau * y.matrix()).array();
  // eq 2 over tau': dv_i/dt = (y_i - v_i) / tau'
  rate.v = (y - v) * network.inverse_tau_adapt;
  return rate;
}

}  // namespace

FreeRunningHalf make_free_running_half(const MatsuokaParams& params) {
  const CpgNetwork full = make_cpg_network(params);
  FreeRunningHalf half;
  half.inverse_tau = 1.0 / full.tau;
  half.weights_over_tau =
      (full.weights.topLeftCorner<kHalf, kHalf>() + full.weights.topRightCorner<kHalf, kHalf>()) *
      half.inverse_tau;
  half.beta_over_tau = full.beta * half.inverse_tau;
  half.u0_over_tau = full.u0 * half.inverse_tau;
  half.inverse_tau_adapt = 1.0 / full.tau_adapt;
  return half;
}

FreeRunningHalfState table_ii_half_state() {
  const CpgState full = table_ii_initial_state();
  FreeRunningHalfState half;
  half.u = full.u.head<kHalf>().array();
  half.v = full.v.head<kHalf>().array();
  return half;
}

Eigen::Array4d outputs(const FreeRunningHalfState& state) {
  return state.u.cwiseMax(0.0);
}

FreeRunningHalfState rk4_step(const FreeRunningHalf& network, const FreeRunningHalfState& state,
                              double dt) {
  const Rates k1 = rates(network, state.u, state.v);
  const Rates k2 = rates(network, state.u + (0.5 * dt) * k1.u, state.v + (0.5 * dt) * k1.v);
  const Rates k3 = rates(network, state.u + (0.5 * dt) * k2.u, state.v + (0.5 * dt) * k2.v);
  const Rates k4 = rates(network, state.u + dt * k3.u, state.v + dt * k3.v);
  FreeRunningHalfState next;
  next.u = state.u + (dt / 6.0) * (k1.u + 2.0 * k2.u + 2.0 * k3.u + k4.u);
  next.v = state.v + (dt / 6.0) * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
  return next;
}

}  // namespace evocpg::cpg
