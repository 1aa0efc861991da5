#pragma once

#include <openssl/x509.h>

#include <filesystem>
#include <string>

#include "core/dds/security_layout.hpp"

namespace evocpg::dds {

// What Cyclone's security plugins would refuse, found before a participant is created and
// said with the file it is about (SecurityError), rather than as a participant that fails to
// start or never matches: every file is there and parses; the CA and the identity's
// certificate are valid now; the certificate was issued by the CA and the key is its own;
// the governance and the permissions are signed by the CA and cover `domain`; the
// permissions grant the certificate's subject and are valid now.
void check_security_files(const SecurityFiles& files, int domain);

// The XML of an S/MIME document signed by `ca` (read from `ca_file`), verified as DDS
// Security verifies it.
std::string verified_document(const std::filesystem::path& file, X509& ca,
                              const std::filesystem::path& ca_file);

// SecurityError unless the certificate is valid now.
void require_valid_now(const X509& certificate, const std::filesystem::path& file);

}  // namespace evocpg::dds
