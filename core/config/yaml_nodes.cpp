#include "core/config/yaml_nodes.hpp"

namespace evocpg::config {

Location location_of(const YAML::Node& node, const std::string& source) {
  const YAML::Mark mark = node.Mark();
  return {source, mark.line + 1, mark.column + 1};
}

std::string key_text(const YAML::Node& key) {
  return key.IsScalar() ? key.Scalar() : "";
}

}  // namespace evocpg::config
