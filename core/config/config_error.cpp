#include "core/config/config_error.hpp"

#include <utility>

namespace evocpg::config {

namespace {
std::string message(const Location& where, const std::string& key, const std::string& problem) {
  std::string text = describe(where) + ": ";
  if (!key.empty()) text += shown_text(key) + ": ";
  return text + problem;
}
}  // namespace

ConfigError::ConfigError(Location where, std::string key, const std::string& problem)
    : std::runtime_error(message(where, key, problem)),
      where_(std::move(where)),
      key_(std::move(key)),
      problem_(problem) {}

}  // namespace evocpg::config
