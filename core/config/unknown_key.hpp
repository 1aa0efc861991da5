#pragma once

#include <string>

#include "core/config/config_error.hpp"
#include "core/config/schema.hpp"

namespace evocpg::config {

// The error for a key `path` the schema does not declare, with the keys the user may have
// meant as hints. `path` less `prefix` is what the schema is asked about: an entry of
// `parameters:` names a key of the schema, and its hints keep the prefix.
ConfigError unknown_key(const Schema& schema, const std::string& path, const Location& where,
                        const std::string& prefix = "");

}  // namespace evocpg::config
