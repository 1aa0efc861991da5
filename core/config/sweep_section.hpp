#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "core/config/sweep.hpp"
#include "core/config/written_keys.hpp"

namespace evocpg::config {

// The `sweep:` section of a config read from `source`: its `grid` and `zip` axes, each key
// path noted in `written`. Values stay YAML text here; each is validated when the sweep is
// expanded, as an assignment located at its own line. Throws ConfigError naming the line and
// key of a section that is not a map of grid and/or zip, an axis that is not a non-empty list
// of single values, a key swept twice, zipped lists of different lengths, or a sweep of
// nothing.
Sweep parse_sweep_section(const YAML::Node& section, const std::string& source,
                          WrittenKeys& written);

}  // namespace evocpg::config
