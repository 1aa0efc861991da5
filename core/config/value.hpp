#pragma once

#include <cstdint>
#include <string>
#include <variant>

namespace evocpg::config {

// A config leaf. std::monostate is YAML's null, used by values that default to another one
// (gait.ux defaults to gait.uz).
using Value = std::variant<std::monostate, bool, std::int64_t, double, std::string>;

enum class Kind { boolean, integer, real, text, choice };

// Where a value came from, so every error can point at it.
struct Location {
  std::string source;  // a file path, or "command line"
  int line = 0;        // 1-based; 0 when unknown (defaults)
  int column = 0;
};

std::string describe(const Location& where);  // "file:line:column" or "default"
std::string to_text(const Value& value);      // canonical, round-trip exact for doubles

}  // namespace evocpg::config
