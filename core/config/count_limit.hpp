#pragma once

#include <optional>
#include <string>
#include <vector>

namespace evocpg::config {

class Config;

// One factor of a derived count: the sum of some keys plus a constant, multiplying the count
// or dividing it.
struct CountTerm {
  std::vector<std::string> summed;
  double offset = 0.0;  // e.g. 1 for the initial generation in qea.generations + 1
  bool divides = false;
};

// A count the program derives from several keys, such as a walk's steps, its duration over
// the control period. Each key's own range does not bound it (a day over a microsecond is
// 8.6e10 steps), so the schema bounds the product too: it stays well inside the integers the
// code counts in, allocations stay sane, and a run stays finite.
struct CountLimit {
  std::string what;  // "control steps of a walk"
  std::vector<CountTerm> terms;
  std::optional<double> min;
  std::optional<double> max;
  // Only when this key holds this value (empty: always), e.g. objective = knapsack.
  std::string when_key;
  std::string when_value;
};

// Throws ConfigError naming a key the count depends on (the first one the config sets, at
// its place) when a count of the config's schema leaves its range. A key the optimiser sets
// is taken at the end of its parameter range that is worst for the bound, so no candidate
// can leave it either.
void check_count_limits(const Config& config);

}  // namespace evocpg::config
