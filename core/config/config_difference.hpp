#pragma once

#include <string>
#include <vector>

#include "core/config/config.hpp"

namespace evocpg::config {

// A key that changes results and has another value in one config than in the other: what
// makes their hashes differ, in words. `absent` stands for a key one of them leaves at a
// default that is not hashed.
struct ConfigDifference {
  std::string key;  // dotted, "parameters.cpg.tau" for a parameter entry
  std::string before;
  std::string after;
};

inline constexpr const char* absent_value = "(not set)";

// Every such key, in the order of canonical(); empty when the hashes are equal.
std::vector<ConfigDifference> differences(const Config& before, const Config& after);

// "key: BEFORE in `before_name`, AFTER in `after_name`", one a line, each line indented.
std::string describe(const std::vector<ConfigDifference>& differences,
                     const std::string& before_name, const std::string& after_name);

}  // namespace evocpg::config
