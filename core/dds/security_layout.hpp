#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

namespace evocpg::dds {

// Who a participant is under DDS Security: a master publishes announcements and tasks and
// reads what workers write; a worker the other way round (security_documents.hpp).
enum class SecurityRole { master, worker };

std::string_view to_string(SecurityRole role);

// A security directory (README, Security), as `evocpg security init DIR` makes it:
//   DIR/ca.pem, DIR/ca.key   the CA, which issues every certificate and signs every
//                            document; its key is needed only to issue, on one host
//   DIR/governance.p7s       what the domain protects, the same on every host
//   DIR/<role>/cert.pem, key.pem, permissions.p7s
//                            an identity of the role and what it may publish and read
// Masters (evaluator.security: DIR) use DIR/master, workers (worker --security DIR) DIR/worker.
struct SecurityFiles {
  std::filesystem::path ca;
  std::filesystem::path governance;
  std::filesystem::path certificate;
  std::filesystem::path key;
  std::filesystem::path permissions;
};

SecurityFiles security_files(const std::filesystem::path& directory, SecurityRole role);
// The same, or none without a directory (DDS Security off).
std::optional<SecurityFiles> security_identity(const std::filesystem::path& directory,
                                               SecurityRole role);
std::filesystem::path ca_key_file(const std::filesystem::path& directory);

}  // namespace evocpg::dds
