#pragma once

#include <Eigen/Core>
#include <cstddef>

namespace evocpg::cpg {

// Matsuoka neural oscillator network, eqs 1-3 of the paper. The network description
// (MatsuokaNetwork) is immutable; the evolving quantities live in MatsuokaState, so one
// network can drive any number of independent rollouts.

inline constexpr int kCpgNeurons = 8;

template <int N>
using NeuronVector = Eigen::Matrix<double, N, 1>;
template <int N>
using WeightMatrix = Eigen::Matrix<double, N, N>;

using CpgVector = NeuronVector<kCpgNeurons>;
using CpgWeights = WeightMatrix<kCpgNeurons>;

// The paper's parameterisation of the eight-neuron CPG. tau is the paper's A_tau in
// seconds; tau_ratio = tau / tau' (the paper uses 1/2, so tau' = 2 tau).
struct MatsuokaParams {
  double tau = 1.0;
  double tau_ratio = 0.5;
  // beta and u0 are not given by the paper. With the paper's w1, w2 these values give
  // |y1 - y2| and |y3 - y4| amplitudes of 1 at a quarter-period lag, which is what f1 (eq 23)
  // asks for, so the published weights are (near-)optimal for f1.
  double beta = 2.5;
  double u0 = 1.7886;
  double w1 = 4.718;
  double w2 = -3.907;

  friend bool operator==(const MatsuokaParams&, const MatsuokaParams&) = default;
};

template <int N>
struct MatsuokaNetwork {
  double tau = 1.0;        // s, eq 1
  double tau_adapt = 2.0;  // s, the paper's tau' in eq 2
  double beta = 2.5;       // weight of self-inhibition, eq 1
  double u0 = 1.0;         // tonic input, eq 1
  // weights(i, j) is w_ij: it multiplies y_j in the equation of neuron i.
  WeightMatrix<N> weights = WeightMatrix<N>::Zero();
};

template <int N>
struct MatsuokaState {
  NeuronVector<N> u = NeuronVector<N>::Zero();  // inner state
  NeuronVector<N> v = NeuronVector<N>::Zero();  // self-inhibition state
};

using CpgNetwork = MatsuokaNetwork<kCpgNeurons>;
using CpgState = MatsuokaState<kCpgNeurons>;

// Table I. Neuron indices are zero-based here: neuron i of the paper is row i - 1.
CpgWeights weight_matrix(double w1, double w2);

CpgNetwork make_cpg_network(const MatsuokaParams& params);

// Table II.
CpgState table_ii_initial_state();

// Eq 3: y_i = max(0, u_i).
template <int N>
NeuronVector<N> outputs(const MatsuokaState<N>& state);

// Eqs 1-2 solved for the time derivatives, with the sensory input feed held as given.
template <int N>
MatsuokaState<N> derivative(const MatsuokaNetwork<N>& network, const MatsuokaState<N>& state,
                            const NeuronVector<N>& feed);

// One classical fourth-order Runge-Kutta step of eqs 1-2 with feed constant over the step.
template <int N>
MatsuokaState<N> rk4_step(const MatsuokaNetwork<N>& network, const MatsuokaState<N>& state,
                          const NeuronVector<N>& feed, double dt);

// Two mutually inhibiting neurons (w_12 = w_21 = mutual_weight): Matsuoka's half-centre
// oscillator, which oscillates for 1 + tau/tau' < mutual_weight < 1 + beta.
MatsuokaNetwork<2> make_half_centre(double tau, double tau_adapt, double beta, double u0,
                                    double mutual_weight);

extern template NeuronVector<2> outputs(const MatsuokaState<2>&);
extern template NeuronVector<kCpgNeurons> outputs(const MatsuokaState<kCpgNeurons>&);
extern template MatsuokaState<2> derivative(const MatsuokaNetwork<2>&, const MatsuokaState<2>&,
                                            const NeuronVector<2>&);
extern template MatsuokaState<kCpgNeurons> derivative(const MatsuokaNetwork<kCpgNeurons>&,
                                                      const MatsuokaState<kCpgNeurons>&,
                                                      const NeuronVector<kCpgNeurons>&);
extern template MatsuokaState<2> rk4_step(const MatsuokaNetwork<2>&, const MatsuokaState<2>&,
                                          const NeuronVector<2>&, double);
extern template MatsuokaState<kCpgNeurons> rk4_step(const MatsuokaNetwork<kCpgNeurons>&,
                                                    const MatsuokaState<kCpgNeurons>&,
                                                    const NeuronVector<kCpgNeurons>&, double);

}  // namespace evocpg::cpg
