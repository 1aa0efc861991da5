#include "cpg/matsuoka.hpp"

namespace evocpg::cpg {

CpgWeights weight_matrix(double w1, double w2) {
  // Table I, written with the paper's one-based indices.
  CpgWeights w = CpgWeights::Zero();
  const auto set = [&w](int i, int j, double value) { w(i - 1, j - 1) = value; };
  // Mutual inhibition inside each half-centre pair (y_{2n-1}, y_{2n}).
  set(1, 2, 2.0), set(2, 1, 2.0), set(3, 4, 2.0), set(4, 3, 2.0);
  set(5, 6, 2.0), set(6, 5, 2.0), set(7, 8, 2.0), set(8, 7, 2.0);
  // Pair 1-2 in phase with 5-6, pair 3-4 in phase with 7-8.
  set(1, 6, 0.5), set(6, 1, 0.5), set(2, 5, 0.5), set(5, 2, 0.5);
  set(3, 8, 0.5), set(8, 3, 0.5), set(4, 7, 0.5), set(7, 4, 0.5);
  // The evolved quarter-period coupling between pairs 1-2 and 3-4 ...
  set(1, 3, w1), set(1, 4, w2), set(2, 3, w2), set(2, 4, w1);
  set(3, 1, w2), set(3, 2, w1), set(4, 1, w1), set(4, 2, w2);
  // ... and the same between pairs 5-6 and 7-8.
  set(5, 7, w1), set(5, 8, w2), set(6, 7, w2), set(6, 8, w1);
  set(7, 5, w2), set(7, 6, w1), set(8, 5, w1), set(8, 6, w2);
  return w;
}

CpgNetwork make_cpg_network(const MatsuokaParams& params) {
  CpgNetwork network;
  network.tau = params.tau;
  network.tau_adapt = params.tau / params.tau_ratio;
  network.beta = params.beta;
  network.u0 = params.u0;
  network.weights = weight_matrix(params.w1, params.w2);
  return network;
}

CpgState table_ii_initial_state() {
  CpgState state;
  state.u << 0.3055, 0.3055, -0.3788, 0.8783, 0.3055, 0.3055, -0.3788, 0.8783;
  state.v << 0.1242, 0.5591, 0.2319, 0.5280, 0.1242, 0.5591, 0.2319, 0.5280;
  return state;
}

template <int N>
NeuronVector<N> outputs(const MatsuokaState<N>& state) {
  return state.u.cwiseMax(0.0);  // eq 3
}

template <int N>
MatsuokaState<N> derivative(const MatsuokaNetwork<N>& network, const MatsuokaState<N>& state,
                            const NeuronVector<N>& feed) {
  const NeuronVector<N> y = outputs(state);
  MatsuokaState<N> rate;
  // eq 1: tau du_i/dt = -u_i - sum_j w_ij y_j - beta v_i + u0 + feed_i
  rate.u = (-state.u - network.weights * y - network.beta * state.v + feed +
            NeuronVector<N>::Constant(network.u0)) /
           network.tau;
  // eq 2: tau' dv_i/dt = -v_i + y_i
  rate.v = (y - state.v) / network.tau_adapt;
  return rate;
}

// The right-hand side of eqs 1-2 is Lipschitz but only piecewise smooth: its derivative
// jumps where some u_i crosses zero (eq 3). A step that straddles such a kink is only locally
// second-order accurate, so the global error converges irregularly at about second order
// (max state error after 10 tau from Table II: 7e-4 at dt = tau/64, 2e-6 at tau/1024, 4e-8 at
// tau/8192), still far better than Euler (3e-2 at tau/10000). Limit-cycle quantities converge
// faster because the orbit is attracting: at dt = tau/500 period, amplitude and phase lag are
// within 2e-6 of their dt -> 0 values. feed is held constant over the step because it comes
// from sensors sampled once per control step (zero-order hold).
template <int N>
MatsuokaState<N> rk4_step(const MatsuokaNetwork<N>& network, const MatsuokaState<N>& state,
                          const NeuronVector<N>& feed, double dt) {
  const auto shifted = [&state](const MatsuokaState<N>& rate, double h) {
    MatsuokaState<N> s;
    s.u = state.u + h * rate.u;
    s.v = state.v + h * rate.v;
    return s;
  };
  const MatsuokaState<N> k1 = derivative(network, state, feed);
  const MatsuokaState<N> k2 = derivative(network, shifted(k1, 0.5 * dt), feed);
  const MatsuokaState<N> k3 = derivative(network, shifted(k2, 0.5 * dt), feed);
  const MatsuokaState<N> k4 = derivative(network, shifted(k3, dt), feed);
  MatsuokaState<N> next;
  next.u = state.u + (dt / 6.0) * (k1.u + 2.0 * k2.u + 2.0 * k3.u + k4.u);
  next.v = state.v + (dt / 6.0) * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
  return next;
}

MatsuokaNetwork<2> make_half_centre(double tau, double tau_adapt, double beta, double u0,
                                    double mutual_weight) {
  MatsuokaNetwork<2> network;
  network.tau = tau;
  network.tau_adapt = tau_adapt;
  network.beta = beta;
  network.u0 = u0;
  network.weights << 0.0, mutual_weight, mutual_weight, 0.0;
  return network;
}

template NeuronVector<2> outputs(const MatsuokaState<2>&);
template NeuronVector<kCpgNeurons> outputs(const MatsuokaState<kCpgNeurons>&);
template MatsuokaState<2> derivative(const MatsuokaNetwork<2>&, const MatsuokaState<2>&,
                                     const NeuronVector<2>&);
template MatsuokaState<kCpgNeurons> derivative(const MatsuokaNetwork<kCpgNeurons>&,
                                               const MatsuokaState<kCpgNeurons>&,
                                               const NeuronVector<kCpgNeurons>&);
template MatsuokaState<2> rk4_step(const MatsuokaNetwork<2>&, const MatsuokaState<2>&,
                                   const NeuronVector<2>&, double);
template MatsuokaState<kCpgNeurons> rk4_step(const MatsuokaNetwork<kCpgNeurons>&,
                                             const MatsuokaState<kCpgNeurons>&,
                                             const NeuronVector<kCpgNeurons>&, double);

}  // namespace evocpg::cpg
