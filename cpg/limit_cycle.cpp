#include "cpg/limit_cycle.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "cpg/free_running_half.hpp"

namespace evocpg::cpg {

namespace {

// Samples y1 - y2 and y3 - y4 of any network whose first four outputs are neurons 1-4.
template <typename Network, typename State, typename Step>
PairDifferences sample_pair_differences(const Network& network, State state, Step step, double tau,
                                        const LimitCycleSettings& settings) {
  const double dt = settings.dt * tau;
  const auto total_steps = static_cast<std::size_t>(std::llround(settings.duration / settings.dt));
  const auto transient_steps =
      static_cast<std::size_t>(std::llround(settings.transient / settings.dt));
  PairDifferences out;
  out.dt = dt;
  out.start_time = static_cast<double>(transient_steps) * dt;
  out.d12.reserve(total_steps + 1 - std::min(total_steps, transient_steps));
  out.d34.reserve(out.d12.capacity());
  for (std::size_t step_index = 0; step_index <= total_steps; ++step_index) {
    if (step_index >= transient_steps) {
      const auto y = outputs(state);
      out.d12.push_back(y[0] - y[1]);
      out.d34.push_back(y[2] - y[3]);
    }
    state = step(network, state, dt);
  }
  return out;
}

}  // namespace

PairDifferences simulate_pair_differences(const MatsuokaParams& params,
                                          const LimitCycleSettings& settings) {
  if (settings.mirrored_half) {
    return sample_pair_differences(
        make_free_running_half(params), table_ii_half_state(),
        [](const FreeRunningHalf& network, const FreeRunningHalfState& state, double dt) {
          return rk4_step(network, state, dt);
        },
        params.tau, settings);
  }
  const CpgVector no_feed = CpgVector::Zero();
  return sample_pair_differences(
      make_cpg_network(params), table_ii_initial_state(),
      [&no_feed](const CpgNetwork& network, const CpgState& state, double dt) {
        return rk4_step(network, state, no_feed, dt);
      },
      params.tau, settings);
}

LimitCycle analyse_limit_cycle(const PairDifferences& differences,
                               const OscillationCriteria& criteria) {
  LimitCycle cycle;
  const OscillationAnalysis a12 =
      analyse_oscillation(differences.d12, differences.dt, differences.start_time, criteria);
  const OscillationAnalysis a34 =
      analyse_oscillation(differences.d34, differences.dt, differences.start_time, criteria);
  cycle.amplitude_12 = a12.amplitude;
  cycle.amplitude_34 = a34.amplitude;
  if (!a12.oscillating) {
    cycle.reason = "y1 - y2: " + a12.reason;
    return cycle;
  }
  if (!a34.oscillating) {
    cycle.reason = "y3 - y4: " + a34.reason;
    return cycle;
  }
  cycle.period = a12.period;
  // Eq 23's Delta T_m = t_m(3,4) - t_m(1,2): for each maximum of y1 - y2 the first maximum of
  // y3 - y4 after it, averaged over every pair inside the window.
  double lag_sum = 0.0;
  int lag_count = 0;
  auto next34 = a34.maxima_times.begin();
  for (const double t12 : a12.maxima_times) {
    next34 = std::upper_bound(next34, a34.maxima_times.end(), t12);
    if (next34 == a34.maxima_times.end()) break;
    lag_sum += *next34 - t12;
    ++lag_count;
  }
  if (lag_count == 0) {
    cycle.reason = "no maximum of y3 - y4 follows a maximum of y1 - y2";
    return cycle;
  }
  cycle.phase_lag = lag_sum / lag_count;
  cycle.oscillating = true;
  return cycle;
}

LimitCycle measure_limit_cycle(const MatsuokaParams& params, const LimitCycleSettings& settings) {
  return analyse_limit_cycle(simulate_pair_differences(params, settings), settings.criteria);
}

}  // namespace evocpg::cpg
