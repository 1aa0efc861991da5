#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/eval/objective.hpp"
#include "core/eval/search_space.hpp"

namespace evocpg {

// Everything an optimiser and the generation loop need to know about what is optimised: the
// objective, the space its candidates live in, the direction, and a repair for constrained
// encodings. Built once per run from the config (objectives/problem.hpp: make_problem).
struct Problem {
  std::unique_ptr<Objective> objective;
  SearchSpace space;
  Repair repair;  // empty unless the encoding has constraints (knapsack)
  bool minimize = true;
  // For objectives over config keys: the keys, in the order of the search space.
  std::vector<std::string> config_paths;

  // A problem of binary decisions whose candidates need a repair: no continuous box to
  // search, only bit strings.
  bool binary() const { return static_cast<bool>(repair); }
};

}  // namespace evocpg
