#include "cpg/oscillation_analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace evocpg::cpg {

namespace {

// Vertex of the parabola through three equally spaced samples around a discrete maximum:
// offset in samples from the middle one, in [-0.5, 0.5].
double parabolic_peak_offset(double before, double at, double after) {
  const double curvature = before - 2.0 * at + after;
  if (curvature >= 0.0) return 0.0;  // flat top: the middle sample is as good as any
  return std::clamp(0.5 * (before - after) / curvature, -0.5, 0.5);
}

struct Cycle {
  double peak_time;
  double peak;
  double trough;
};

// Cycles are delimited by a Schmitt trigger around the mid level (thresholds high and low) so
// that ripple or a flat segment (y_i = 0 clips the outputs) cannot count as extra cycles. One
// maximum is taken between each upward and the following downward threshold crossing.
std::vector<Cycle> schmitt_cycles(std::span<const double> samples, double dt, double start_time,
                                  double high, double low) {
  std::vector<Cycle> cycles;
  bool above = samples[0] > high;
  bool armed = false;  // a full low excursion was seen, so the next high excursion is a cycle
  std::size_t peak_index = 0;
  double trough = samples[0];
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double x = samples[k];
    if (above) {
      if (x > samples[peak_index]) peak_index = k;
      if (x < low) {
        if (armed && peak_index > 0 && peak_index + 1 < samples.size()) {
          const double offset = parabolic_peak_offset(samples[peak_index - 1], samples[peak_index],
                                                      samples[peak_index + 1]);
          cycles.push_back({start_time + (static_cast<double>(peak_index) + offset) * dt,
                            samples[peak_index], trough});
        }
        above = false;
        armed = true;
        trough = x;
      }
    } else {
      trough = std::min(trough, x);
      if (x > high) {
        above = true;
        peak_index = k;
      }
    }
  }
  return cycles;
}

}  // namespace

OscillationAnalysis analyse_oscillation(std::span<const double> samples, double dt,
                                        double start_time, const OscillationCriteria& criteria) {
  OscillationAnalysis result;
  if (samples.size() < 3) {
    result.reason = "window shorter than three samples";
    return result;
  }
  if (!std::all_of(samples.begin(), samples.end(), [](double x) { return std::isfinite(x); })) {
    result.reason = "signal is not finite (the network diverged)";
    return result;
  }
  const auto [min_it, max_it] = std::minmax_element(samples.begin(), samples.end());
  result.amplitude = 0.5 * (*max_it - *min_it);
  result.mean = 0.5 * (*max_it + *min_it);
  if (!(result.amplitude >= criteria.min_amplitude)) {
    result.reason = fmt::format("amplitude {:.3g} below {:.3g} (fixed point)", result.amplitude,
                                criteria.min_amplitude);
    return result;
  }

  const std::vector<Cycle> cycles =
      schmitt_cycles(samples, dt, start_time, result.mean + 0.5 * result.amplitude,
                     result.mean - 0.5 * result.amplitude);
  if (static_cast<int>(cycles.size()) < criteria.min_cycles + 1) {
    // A runaway (amplitude growing without bound) also ends here: the mid level is set by
    // its last values, so the earlier swings never cross the trigger band.
    result.reason = fmt::format("only {} maxima in the window, need {} (amplitude {:.3g})",
                                cycles.size(), criteria.min_cycles + 1, result.amplitude);
    return result;
  }
  const double first_swing = cycles.front().peak - cycles.front().trough;
  const double last_swing = cycles.back().peak - cycles.back().trough;
  const double decay = (first_swing - last_swing) / first_swing;
  if (decay > criteria.max_relative_change) {
    result.reason =
        fmt::format("peak-to-peak swing decays by {:.2g}% over the window", 100.0 * decay);
    return result;
  }
  if (-decay > criteria.max_relative_change) {
    result.reason = fmt::format(
        "peak-to-peak swing grows by {:.2g}% over the window (no limit "
        "cycle reached)",
        -100.0 * decay);
    return result;
  }
  for (const Cycle& cycle : cycles) result.maxima_times.push_back(cycle.peak_time);
  result.period = (result.maxima_times.back() - result.maxima_times.front()) /
                  static_cast<double>(result.maxima_times.size() - 1);
  result.oscillating = true;
  return result;
}

}  // namespace evocpg::cpg
