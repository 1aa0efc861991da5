#pragma once

#include <filesystem>
#include <string>

#include "core/dds/security_layout.hpp"

namespace evocpg::dds {

// Cyclone's own configuration of DDS Security for a participant with these files, as one
// more configuration source: its <Security> section, which loads the builtin plugins
// (PKI-DH authentication, access control from the signed governance and permissions,
// AES-GCM cryptography) from security_plugin_directory().
std::string cyclone_security_config(const SecurityFiles& files);

// Where the libdds_security_{auth,ac,crypto}.so of the Cyclone DDS this program links are:
// beside its libddsc, or, as Debian installs them, in its libddsc0debian folder. Throws
// std::runtime_error when neither holds them.
std::filesystem::path security_plugin_directory();

}  // namespace evocpg::dds
