#include "core/config/unknown_key.hpp"

#include <vector>

namespace evocpg::config {

ConfigError unknown_key(const Schema& schema, const std::string& path, const Location& where,
                        const std::string& prefix) {
  const std::vector<std::string> hints = prefix.empty()
                                             ? schema.suggestions(path, {"parameters", "sweep"})
                                             : schema.suggestions(path.substr(prefix.size()));
  std::string hint;
  for (std::size_t i = 0; i < hints.size(); ++i) {
    hint += (i == 0 ? "" : i + 1 == hints.size() ? " or " : ", ") + ("'" + prefix + hints[i] + "'");
  }
  return ConfigError(where, path,
                     "unknown key" + (hint.empty() ? "" : " (did you mean " + hint + "?)"));
}

}  // namespace evocpg::config
