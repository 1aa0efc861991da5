#include "cpg/f1.hpp"

#include <algorithm>
#include <cmath>

#include "cpg/limit_cycle.hpp"

namespace evocpg::cpg {

Evaluation evaluate_f1(const MatsuokaParams& params, double uz, const F1Params& f1) {
  const LimitCycleSettings settings{.duration = f1.duration,
                                    .transient = f1.transient,
                                    .dt = f1.dt,
                                    .mirrored_half = f1.mirrored_half,
                                    .criteria = f1.criteria};
  const PairDifferences differences = simulate_pair_differences(params, settings);
  const LimitCycle cycle = analyse_limit_cycle(differences, f1.criteria);

  Evaluation evaluation;
  evaluation.metrics["amplitude_12"] = cycle.amplitude_12;
  evaluation.metrics["amplitude_34"] = cycle.amplitude_34;
  if (!cycle.oscillating) {
    evaluation.fitness = f1.penalty;
    evaluation.status = EvalStatus::no_oscillation;
    evaluation.reason = cycle.reason;
    return evaluation;
  }
  const auto in_band = std::count_if(differences.d12.begin(), differences.d12.end(),
                                     [uz](double d) { return std::abs(d) < uz; });
  evaluation.metrics["period"] = cycle.period;
  evaluation.metrics["phase_lag"] = cycle.phase_lag;
  evaluation.metrics["phase_lag_fraction"] = cycle.phase_lag / cycle.period;
  evaluation.metrics["ds_fraction"] =
      static_cast<double>(in_band) / static_cast<double>(differences.d12.size());
  // eq 23: f1 = k_p |Delta T_m - T_p / 4| + k_a (|A_12 - 1| + |A_34 - 1|)
  evaluation.fitness =
      f1.kp * std::abs(cycle.phase_lag - cycle.period / 4.0) +
      f1.ka * (std::abs(cycle.amplitude_12 - 1.0) + std::abs(cycle.amplitude_34 - 1.0));
  return evaluation;
}

}  // namespace evocpg::cpg
