#include "run/eta.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace evocpg {

double eta_seconds(std::span<const double> generation_times, int remaining_generations) {
  if (remaining_generations <= 0) return 0.0;
  if (generation_times.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t recent = std::min(generation_times.size(), eta_recent_generations);
  const auto last = generation_times.last(recent);
  const double mean = std::accumulate(last.begin(), last.end(), 0.0) / static_cast<double>(recent);
  return mean * remaining_generations;
}

double sweep_eta_seconds(double points_left_s, int running) {
  return points_left_s / std::max(1, running);
}

}  // namespace evocpg
