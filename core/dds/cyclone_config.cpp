#include "core/dds/cyclone_config.hpp"

#include <cstdlib>
#include <string_view>

namespace evocpg::dds {

std::string describe_cyclone_config(const std::string& dds_config) {
  constexpr std::string_view file_scheme = "file://";
  if (dds_config.starts_with(file_scheme)) {
    return "file " + dds_config.substr(file_scheme.size());
  }
  if (!dds_config.empty()) return "the XML given";
  const char* environment = std::getenv("CYCLONEDDS_URI");
  if (environment != nullptr && *environment != '\0') {
    return std::string("CYCLONEDDS_URI=") + environment;
  }
  return "none (no evaluator.dds_config, --dds-config or CYCLONEDDS_URI: Cyclone's defaults)";
}

}  // namespace evocpg::dds
