#pragma once

#include <string>
#include <vector>

#include "cpg/matsuoka.hpp"
#include "cpg/oscillation_analysis.hpp"

namespace evocpg::cpg {

// The free-running (feed = 0) behaviour of the eight-neuron CPG started from Table II:
// what f1 (eq 23) scores and where the gait takes A_{1,2} from.

// Times are in units of tau: the network's dynamics scale exactly with tau (tau' follows
// tau through tau_ratio), so the same settings give the same number of cycles and the same
// integration accuracy for every A_tau.
struct LimitCycleSettings {
  double duration = 60.0;   // tau, total simulated time
  double transient = 20.0;  // tau, discarded before measuring
  double dt = 1e-3;         // tau, RK4 step
  // Integrate the four-neuron reduction of the network (free_running_half.hpp) instead of
  // all eight neurons: three times cheaper, the same limit cycle to 1e-11 s in period and
  // lag. The walk's amplitude normalisation keeps the eight: a walk amplifies any last-bit
  // change of it, and the normalisation is measured once per walk.
  bool mirrored_half = false;
  OscillationCriteria criteria;
};

// y1 - y2 and y3 - y4 sampled every dt_seconds from t = start_time.
struct PairDifferences {
  double start_time = 0.0;  // s
  double dt = 0.0;          // s
  std::vector<double> d12;
  std::vector<double> d34;
};

PairDifferences simulate_pair_differences(const MatsuokaParams& params,
                                          const LimitCycleSettings& settings);

struct LimitCycle {
  bool oscillating = false;
  std::string reason;   // why not, when !oscillating
  double period = 0.0;  // s, of y1 - y2
  double amplitude_12 = 0.0;
  double amplitude_34 = 0.0;
  double phase_lag = 0.0;  // s, mean delay from a maximum of y1 - y2 to the next of y3 - y4
};

LimitCycle analyse_limit_cycle(const PairDifferences& differences,
                               const OscillationCriteria& criteria);

LimitCycle measure_limit_cycle(const MatsuokaParams& params, const LimitCycleSettings& settings);

}  // namespace evocpg::cpg
