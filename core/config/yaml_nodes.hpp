#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "core/config/value.hpp"

namespace evocpg::config {

// Where `node` was written in `source`, 1-based as error messages count.
Location location_of(const YAML::Node& node, const std::string& source);

// A mapping key's text; "" for a key that is a list or map, which no config key is.
std::string key_text(const YAML::Node& key);

}  // namespace evocpg::config
