#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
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

// Text as an error message shows it: control characters escaped, bytes that are not UTF-8
// replaced, and cut to a short prefix, so that a megabyte value is not a megabyte line.
std::string shown_text(std::string_view text);
std::string shown(const Value& value);  // strings quoted

// Why `text` is not valid UTF-8 ("invalid UTF-8 byte at index 3: 0xFF"), or nullopt when it
// is. Every text value must be: the config is hashed and stored as JSON.
std::optional<std::string> utf8_error(std::string_view text);

}  // namespace evocpg::config
