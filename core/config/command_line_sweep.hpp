#pragma once

#include <string>
#include <vector>

#include "core/config/sweep.hpp"

namespace evocpg::config {

// The command line's sweeps, in Hydra's grammar: `key=a,b,c` sweeps `key` over a, b and c as
// a grid axis of `sweep:` would (a comma inside quotes, brackets or braces is the value's
// own). The other arguments stay overrides.
struct CommandLineSweep {
  std::vector<std::string> overrides;
  std::vector<SweepAxis> axes;
};

// Throws ConfigError for an empty value between commas.
CommandLineSweep split_command_line_sweep(const std::vector<std::string>& arguments);

}  // namespace evocpg::config
