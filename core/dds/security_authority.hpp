#pragma once

#include <chrono>
#include <filesystem>
#include <string>

#include "core/dds/security_layout.hpp"

namespace evocpg::dds {

// When an issued identity (its certificate and its permissions) is valid.
struct Validity {
  std::chrono::system_clock::time_point not_before;
  std::chrono::system_clock::time_point not_after;
};
// From an hour ago (clocks of hosts differ a little) for `days`.
Validity valid_for(std::chrono::days days);

// The certificate authority of `evocpg security`: CA, identities and signed documents of a
// security directory (security_layout.hpp), with OpenSSL. Keys are ECDSA P-256, signatures
// SHA-256, documents S/MIME as DDS Security reads them; nothing existing is overwritten
// (SecurityError naming the file).
//
// A new directory: a CA (valid ten years, or as long as `identities` if longer), the
// governance of `domain`, and an identity of each role, named after its role, valid as
// `identities` says.
void create_security_directory(const std::filesystem::path& directory, int domain,
                               const Validity& identities);

// One more identity of `role`, named `name` (letters, digits, '.', '_', '-'), issued by the
// CA of `ca_directory` for the domain its governance covers, into `out`: `out` becomes a
// security directory for one host (ca.pem, governance.p7s and `role`'s three files).
void issue_identity(const std::filesystem::path& ca_directory, SecurityRole role,
                    const std::string& name, const std::filesystem::path& out,
                    const Validity& validity);

}  // namespace evocpg::dds
