#pragma once

#include "core/eval/evaluation.hpp"
#include "cpg/matsuoka.hpp"
#include "cpg/oscillation_analysis.hpp"

namespace evocpg::cpg {

// Eq 23, the objective of the first QEA process: the free-running CPG should have
// y3 - y4 a quarter period behind y1 - y2 and both differences at unit amplitude.
struct F1Params {
  double kp = 5.0;  // 1/s, the paper's k_p
  // The paper reports "k_p and k_r were taken as 5.0 and 1.0" in the section on f1, where
  // only k_p and k_a exist; k_r belongs to f2, so 1.0 is read as k_a. With it a 1% phase
  // error (0.0037 s at T_p = 1.47 s) costs 0.018 and a 1% amplitude error 0.01: both terms
  // matter at the same scale.
  double ka = 1.0;
  // duration, transient and dt are in units of tau (see LimitCycleSettings). The Table II
  // start reaches the limit cycle with a deviation that halves every cycle: peak amplitude
  // within 1e-3 after 10 tau and 1e-5 after 20 tau, so 20 tau are discarded and the
  // remaining 40 tau (27 cycles at the paper's weights) are measured.
  double duration = 60.0;
  double transient = 20.0;
  double dt = 2e-3;  // period, lag and amplitudes within 2e-6 of the dt -> 0 limit
  // The four-neuron reduction (LimitCycleSettings::mirrored_half); false runs all eight.
  bool mirrored_half = true;
  // Worse than any oscillating network worth keeping: over w1 in [0, 8], w2 in [-8, 0] the
  // largest f1 of a network that passes the oscillation checks is 70 (a 29-unit amplitude).
  double penalty = 100.0;
  OscillationCriteria criteria;
};

// Metrics: period (s), phase_lag (Delta T_m, s), phase_lag_fraction (Delta T_m / T_p),
// amplitude_12, amplitude_34, ds_fraction (share of the measured window with
// |y1 - y2| < uz, the double-support share eqs 13-14 would give).
Evaluation evaluate_f1(const MatsuokaParams& params, double uz, const F1Params& f1);

}  // namespace evocpg::cpg
