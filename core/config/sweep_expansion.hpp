#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/config/config.hpp"

namespace evocpg::config {

// One run of a sweep: the values it sets (in axis order) and the config they give.
struct SweepPoint {
  std::vector<std::pair<std::string, std::string>> assignments;  // path, value as written
  Config config;                                                 // without a sweep section
};

// Every combination the config's sweep section describes, each validated like a value in the
// file (ConfigError at the value's line otherwise). A config without a sweep gives itself.
std::vector<SweepPoint> expand_sweep(const Config& base);

// The swept keys, in the order of SweepPoint::assignments.
std::vector<std::string> swept_paths(const Sweep& sweep);

}  // namespace evocpg::config
