#include "core/dds/verification.hpp"

#include <fmt/format.h>

#include <bit>
#include <map>
#include <string_view>

#include "core/eval/seeding.hpp"

namespace evocpg::dds {

namespace {

bool records_wall_time(std::string_view metric) {
  return metric.rfind("wall_time", 0) == 0;
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// The metrics that are results, not records.
std::map<std::string, double> result_metrics(const Evaluation& evaluation) {
  std::map<std::string, double> metrics;
  for (const auto& [name, value] : evaluation.metrics) {
    if (!records_wall_time(name)) metrics.emplace(name, value);
  }
  return metrics;
}

}  // namespace

bool chosen_for_verification(std::uint64_t seed, double fraction) {
  // A stream of its own: "verify" mixed into the seed, then the top 53 bits as [0, 1).
  const std::uint64_t draw = mix64(seed ^ 0x766572696679ULL);
  return static_cast<double>(draw >> 11) * 0x1.0p-53 < fraction;
}

bool same_evaluation(const Evaluation& a, const Evaluation& b) {
  return evaluation_difference(a, b).empty();
}

std::string evaluation_difference(const Evaluation& a, const Evaluation& b) {
  if (!same_bits(a.fitness, b.fitness)) {
    return fmt::format("fitness {:.17g} against {:.17g}", a.fitness, b.fitness);
  }
  if (a.status != b.status) {
    return fmt::format("status {} against {}", to_string(a.status), to_string(b.status));
  }
  if (a.reason != b.reason) return fmt::format("reason '{}' against '{}'", a.reason, b.reason);
  const auto metrics_a = result_metrics(a);
  const auto metrics_b = result_metrics(b);
  for (const auto& [name, value] : metrics_a) {
    const auto other = metrics_b.find(name);
    if (other == metrics_b.end()) return fmt::format("metric {} against none", name);
    if (!same_bits(value, other->second)) {
      return fmt::format("metric {} {:.17g} against {:.17g}", name, value, other->second);
    }
  }
  for (const auto& [name, value] : metrics_b) {
    if (!metrics_a.contains(name)) return fmt::format("no metric {} against {:.17g}", name, value);
  }
  return "";
}

}  // namespace evocpg::dds
