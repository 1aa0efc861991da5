#include "core/config/value.hpp"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

namespace evocpg::config {

std::string describe(const Location& where) {
  if (where.line == 0) return where.source;
  return where.source + ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
}

std::string to_text(const Value& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          return "null";
        } else if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          return std::to_string(v);
        } else if constexpr (std::is_same_v<T, double>) {
          // Shortest text that reads back to the same double, with a decimal point or an
          // exponent so YAML reads it back as a float.
          char buffer[32];
          const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
          std::string text(buffer, result.ptr);
          if (std::isfinite(v) && text.find_first_of(".e") == std::string::npos) text += ".0";
          return text;
        } else {
          return nlohmann::json(v).dump();
        }
      },
      value);
}

}  // namespace evocpg::config
