#include "core/config/command_line_sweep.hpp"

#include <yaml-cpp/yaml.h>

#include "core/config/config_error.hpp"

namespace evocpg::config {

namespace {

// The value split at its commas outside quotes, brackets and braces; one piece when none.
std::vector<std::string> top_level_pieces(const std::string& value) {
  std::vector<std::string> pieces(1);
  int depth = 0;
  char quote = 0;
  for (const char c : value) {
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    } else if (c == ',' && depth == 0) {
      pieces.emplace_back();
      continue;
    }
    pieces.back() += c;
  }
  return pieces;
}

// As a user reads the value in a table: a quoted string without its quotes.
std::string text_of(const std::string& yaml) {
  try {
    const YAML::Node node = YAML::Load(yaml);
    if (node.IsScalar()) return node.Scalar();
  } catch (const YAML::Exception&) {
    // Left to the assignment's validation, which names the key.
  }
  return yaml;
}

}  // namespace

CommandLineSweep split_command_line_sweep(const std::vector<std::string>& arguments) {
  const Location where{"command line", 0, 0};
  CommandLineSweep split;
  for (const std::string& argument : arguments) {
    const auto eq = argument.find('=');
    const std::vector<std::string> pieces = eq == std::string::npos
                                                ? std::vector<std::string>{}
                                                : top_level_pieces(argument.substr(eq + 1));
    if (pieces.size() < 2) {
      split.overrides.push_back(argument);
      continue;
    }
    SweepAxis axis{argument.substr(0, eq), {}, where};
    for (const std::string& piece : pieces) {
      if (piece.find_first_not_of(" \t") == std::string::npos) {
        throw ConfigError(where, axis.path, "an empty value in the swept list " + argument);
      }
      axis.values.push_back({piece, text_of(piece), where});
    }
    split.axes.push_back(std::move(axis));
  }
  return split;
}

}  // namespace evocpg::config
