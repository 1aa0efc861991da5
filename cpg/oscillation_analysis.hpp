#pragma once

#include <span>
#include <string>
#include <vector>

namespace evocpg::cpg {

// Period, amplitude and peak times of a uniformly sampled signal, plus a verdict on
// whether it is a sustained oscillation at all.

struct OscillationCriteria {
  // Fewer complete cycles than this in the window cannot give a trustworthy period.
  int min_cycles = 3;
  // (max - min) / 2 below this counts as a fixed point; the CPG outputs are O(1).
  double min_amplitude = 1e-3;
  // A sustained limit cycle repeats its peak-to-peak swing; a spiral into a fixed point
  // shrinks it every cycle and a runaway grows it. A relative change, first to last cycle
  // of the window, above this is not a limit cycle.
  double max_relative_change = 0.01;
};

struct OscillationAnalysis {
  bool oscillating = false;
  std::string reason;                // why not, when !oscillating
  double period = 0.0;               // s, mean interval between successive maxima
  double amplitude = 0.0;            // (max - min) / 2 over the window
  double mean = 0.0;                 // (max + min) / 2 over the window
  std::vector<double> maxima_times;  // s, one per cycle, sub-sample by parabolic fit
};

// samples[k] is the signal at time start_time + k * dt.
OscillationAnalysis analyse_oscillation(std::span<const double> samples, double dt,
                                        double start_time, const OscillationCriteria& criteria);

}  // namespace evocpg::cpg
