#include "core/dds/security_layout.hpp"

namespace evocpg::dds {

std::string_view to_string(SecurityRole role) {
  return role == SecurityRole::master ? "master" : "worker";
}

SecurityFiles security_files(const std::filesystem::path& directory, SecurityRole role) {
  const std::filesystem::path identity = directory / to_string(role);
  return {directory / "ca.pem", directory / "governance.p7s", identity / "cert.pem",
          identity / "key.pem", identity / "permissions.p7s"};
}

std::optional<SecurityFiles> security_identity(const std::filesystem::path& directory,
                                               SecurityRole role) {
  if (directory.empty()) return std::nullopt;
  return security_files(directory, role);
}

std::filesystem::path ca_key_file(const std::filesystem::path& directory) {
  return directory / "ca.key";
}

}  // namespace evocpg::dds
