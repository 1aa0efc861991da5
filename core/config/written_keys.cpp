#include "core/config/written_keys.hpp"

#include "core/config/config_error.hpp"

namespace evocpg::config {

void WrittenKeys::note(const std::string& path, const Location& where) {
  const auto [first, inserted] = first_written_.emplace(path, where);
  if (!inserted) {
    throw ConfigError(where, path, "duplicate key (also at " + describe(first->second) + ")");
  }
}

}  // namespace evocpg::config
