#pragma once

#include <vector>

#include "objectives/objective_registry.hpp"

namespace evocpg {

// f1 (eq 23), f2 (eq 24), De Jong's F1-F4 (dejong1..dejong4), Han & Kim's 0/1 knapsack and
// the sleep benchmark objective.
std::vector<ObjectiveType> builtin_objectives();

}  // namespace evocpg
