#pragma once

#include <string>
#include <vector>

#include "core/config/value.hpp"

namespace evocpg::config {

// One value of a swept key, kept as YAML so it is validated exactly like the same value
// written in the file, with the place it was written for error messages.
struct SweepValue {
  std::string yaml;  // re-parseable YAML of the value (quotes preserved)
  std::string text;  // as a user reads it, for tables
  Location where;
};

struct SweepAxis {
  std::string path;  // any key an override may set, e.g. gait.uz, seed, parameters.cpg.w1.bits
  std::vector<SweepValue> values;
  Location where;
};

// The `sweep:` section of a config: `grid` axes combine as a cartesian product (first axis
// outermost); the `zip` lists, all of one length, advance together as one more, innermost axis.
struct Sweep {
  std::vector<SweepAxis> grid;
  std::vector<SweepAxis> zip;
  bool empty() const { return grid.empty() && zip.empty(); }
};

}  // namespace evocpg::config
