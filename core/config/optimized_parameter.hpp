#pragma once

#include <string>

#include "core/config/value.hpp"

namespace evocpg::config {

// An entry of the `parameters:` section: a config key the optimiser sets, binary-coded.
struct OptimizedParameter {
  std::string path;
  double min = 0.0;
  double max = 1.0;
  int bits = 16;
  Location where;
};

}  // namespace evocpg::config
