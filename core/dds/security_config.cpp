#include "core/dds/security_config.hpp"

#include <dds/dds.h>
#include <dlfcn.h>
#include <fmt/format.h>

#include <stdexcept>
#include <string_view>

namespace evocpg::dds {

namespace {

std::string xml_escaped(std::string_view text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

std::string uri(const std::filesystem::path& file) {
  return xml_escaped("file:" + std::filesystem::absolute(file).string());
}

std::string plugin(const std::filesystem::path& directory, std::string_view name,
                   std::string_view kind) {
  return fmt::format(
      R"(<Library path="{}" initFunction="init_{}" finalizeFunction="finalize_{}"/>)",
      xml_escaped((directory / fmt::format("libdds_security_{}.so", name)).string()), kind, kind);
}

}  // namespace

std::filesystem::path security_plugin_directory() {
  Dl_info library{};
  if (dladdr(reinterpret_cast<void*>(&dds_create_participant), &library) == 0 ||
      library.dli_fname == nullptr) {
    throw std::runtime_error("cannot tell where the Cyclone DDS library is");
  }
  const std::filesystem::path ddsc = std::filesystem::canonical(library.dli_fname);
  for (const std::filesystem::path& directory :
       {ddsc.parent_path() / "libddsc0debian", ddsc.parent_path()}) {
    if (std::filesystem::exists(directory / "libdds_security_auth.so")) return directory;
  }
  throw std::runtime_error(
      "the DDS Security plugins of Cyclone DDS (libdds_security_auth.so) "
      "are not installed beside " +
      ddsc.string());
}

std::string cyclone_security_config(const SecurityFiles& files) {
  const std::filesystem::path plugins = security_plugin_directory();
  return fmt::format(
      "<CycloneDDS><Domain Id=\"any\"><Security>"
      "<Authentication>{}<IdentityCA>{}</IdentityCA><IdentityCertificate>{}</IdentityCertificate>"
      "<PrivateKey>{}</PrivateKey></Authentication>"
      "<AccessControl>{}<PermissionsCA>{}</PermissionsCA><Governance>{}</Governance>"
      "<Permissions>{}</Permissions></AccessControl>"
      "<Cryptographic>{}</Cryptographic>"
      "</Security></Domain></CycloneDDS>",
      plugin(plugins, "auth", "authentication"), uri(files.ca), uri(files.certificate),
      uri(files.key), plugin(plugins, "ac", "access_control"), uri(files.ca), uri(files.governance),
      uri(files.permissions), plugin(plugins, "crypto", "crypto"));
}

}  // namespace evocpg::dds
