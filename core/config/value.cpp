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

namespace {

constexpr std::size_t kShownCharacters = 80;

bool is_continuation_byte(char c) {
  return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

std::string quoted_json(std::string_view text) {
  return nlohmann::json(std::string(text))
      .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// `quoted` cut after kShownCharacters code points (it is valid UTF-8 by now).
std::string cut(std::string quoted) {
  std::size_t characters = 0;
  for (std::size_t i = 0; i < quoted.size(); ++i) {
    if (is_continuation_byte(quoted[i])) continue;
    if (characters++ == kShownCharacters) {
      quoted.resize(i);
      return quoted + "…";
    }
  }
  return quoted;
}

}  // namespace

std::string shown_text(std::string_view text) {
  const std::string quoted = quoted_json(text);
  return cut(quoted.substr(1, quoted.size() - 2));
}

std::string shown(const Value& value) {
  if (const auto* text = std::get_if<std::string>(&value)) return '"' + shown_text(*text) + '"';
  return to_text(value);
}

std::optional<std::string> utf8_error(std::string_view text) {
  try {
    (void)nlohmann::json(std::string(text)).dump();
    return std::nullopt;
  } catch (const nlohmann::json::type_error& e) {
    // "[json.exception.type_error.316] invalid UTF-8 byte at index 3: 0xFF"
    const std::string what = e.what();
    const auto end_of_id = what.find("] ");
    return end_of_id == std::string::npos ? what : what.substr(end_of_id + 2);
  }
}

}  // namespace evocpg::config
