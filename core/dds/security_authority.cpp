#include "core/dds/security_authority.hpp"

#include <openssl/bn.h>
#include <openssl/ec.h>
#include <openssl/pem.h>
#include <openssl/x509v3.h>

#include <algorithm>
#include <ctime>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "core/dds/openssl_handles.hpp"
#include "core/dds/security_check.hpp"
#include "core/dds/security_documents.hpp"
#include "core/dds/security_error.hpp"

namespace evocpg::dds {

namespace {

using SystemClock = std::chrono::system_clock;
using Extension = std::unique_ptr<X509_EXTENSION, OpenSslFree<X509_EXTENSION, X509_EXTENSION_free>>;
using BigNumber = std::unique_ptr<BIGNUM, OpenSslFree<BIGNUM, BN_free>>;

constexpr std::chrono::days ca_lifetime{3650};

// What a failure of OpenSSL while making `file` is reported as.
[[noreturn]] void fail(const std::filesystem::path& file, const std::string& step) {
  throw SecurityError(file, "cannot " + step + " (" + openssl_errors() + ")");
}

PrivateKey new_key(const std::filesystem::path& file) {
  PrivateKey key(EVP_EC_gen("P-256"));
  if (!key) fail(file, "generate an ECDSA P-256 key");
  return key;
}

struct Subject {
  std::string unit;  // OU: the role, or "ca"
  std::string name;  // CN
};

void add_extension(X509& certificate, X509& issuer, int nid, const char* value,
                   const std::filesystem::path& file) {
  X509V3_CTX context;
  X509V3_set_ctx(&context, &issuer, &certificate, nullptr, nullptr, 0);
  const Extension extension(X509V3_EXT_conf_nid(nullptr, &context, nid, value));
  if (!extension || X509_add_ext(&certificate, extension.get(), -1) != 1) {
    fail(file, std::string("add the extension ") + value);
  }
}

// A certificate of `key` for `subject`, signed by `issuer_key` (the CA's; for the CA itself
// `issuer` is null and the certificate signs itself).
Certificate make_certificate(const Subject& subject, EVP_PKEY& key, X509* issuer,
                             EVP_PKEY& issuer_key, const Validity& validity,
                             const std::filesystem::path& file) {
  Certificate certificate(X509_new());
  if (!certificate || X509_set_version(certificate.get(), X509_VERSION_3) != 1) {
    fail(file, "make a certificate");
  }
  // A random serial: two certificates of one CA never share one.
  const BigNumber serial(BN_new());
  if (!serial || BN_rand(serial.get(), 127, BN_RAND_TOP_ANY, BN_RAND_BOTTOM_ANY) != 1 ||
      BN_to_ASN1_INTEGER(serial.get(), X509_get_serialNumber(certificate.get())) == nullptr) {
    fail(file, "draw a serial number");
  }
  if (ASN1_TIME_set(X509_getm_notBefore(certificate.get()),
                    SystemClock::to_time_t(validity.not_before)) == nullptr ||
      ASN1_TIME_set(X509_getm_notAfter(certificate.get()),
                    SystemClock::to_time_t(validity.not_after)) == nullptr) {
    fail(file, "set the validity");
  }
  X509_NAME* name = X509_get_subject_name(certificate.get());
  const auto add = [&](const char* field, const std::string& value) {
    if (X509_NAME_add_entry_by_txt(name, field, MBSTRING_UTF8,
                                   reinterpret_cast<const unsigned char*>(value.c_str()), -1, -1,
                                   0) != 1) {
      fail(file, "set the subject");
    }
  };
  add("O", "evocpg");
  add("OU", subject.unit);
  add("CN", subject.name);
  X509* signer = issuer != nullptr ? issuer : certificate.get();
  if (X509_set_issuer_name(certificate.get(), X509_get_subject_name(signer)) != 1 ||
      X509_set_pubkey(certificate.get(), &key) != 1) {
    fail(file, "set the issuer and key");
  }
  const bool is_ca = issuer == nullptr;
  add_extension(*certificate, *signer, NID_basic_constraints,
                is_ca ? "critical,CA:TRUE" : "critical,CA:FALSE", file);
  // The CA signs certificates and, as the permissions CA, the documents (S/MIME).
  add_extension(
      *certificate, *signer, NID_key_usage,
      is_ca ? "critical,keyCertSign,cRLSign,digitalSignature" : "critical,digitalSignature", file);
  add_extension(*certificate, *signer, NID_subject_key_identifier, "hash", file);
  if (!is_ca) add_extension(*certificate, *signer, NID_authority_key_identifier, "keyid", file);
  if (X509_sign(certificate.get(), &issuer_key, EVP_sha256()) <= 0) fail(file, "sign");
  return certificate;
}

// `document` signed by the CA as S/MIME, detached and as text, as DDS Security reads it.
std::string signed_document(const std::string& document, X509& ca, EVP_PKEY& ca_key,
                            const std::filesystem::path& file) {
  const Bio in = memory_reader(document);
  constexpr int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  const Pkcs7 signature(PKCS7_sign(&ca, &ca_key, nullptr, in.get(), flags));
  const Bio out = memory_writer();
  if (!signature || SMIME_write_PKCS7(out.get(), signature.get(), in.get(), flags) != 1) {
    fail(file, "sign the document");
  }
  return text_of(out.get());
}

void write_document(const std::string& text, const std::filesystem::path& file) {
  using std::filesystem::perms;
  write_new_file(file, text,
                 perms::owner_read | perms::owner_write | perms::group_read | perms::others_read);
}

void make_directory(const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) throw SecurityError(directory, "cannot be created: " + error.message());
}

void require_name(const std::string& name) {
  const bool allowed =
      !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '.' || c == '_' || c == '-';
      });
  if (!allowed) {
    throw std::invalid_argument("identity name '" + name +
                                "': use 1 to 64 letters, digits, '.', '_' or '-'");
  }
}

// The identity files of `role` in `directory`, issued by the CA.
void write_identity(const std::filesystem::path& directory, SecurityRole role,
                    const std::string& name, int domain, const Validity& validity, X509& ca,
                    EVP_PKEY& ca_key) {
  const SecurityFiles files = security_files(directory, role);
  make_directory(files.certificate.parent_path());
  // An identity never outlives its CA, which would no longer vouch for it.
  Validity bounded = validity;
  std::tm end_of_ca{};
  if (ASN1_TIME_to_tm(X509_get0_notAfter(&ca), &end_of_ca) == 1) {
    bounded.not_after = std::min(bounded.not_after, SystemClock::from_time_t(timegm(&end_of_ca)));
  }
  const PrivateKey key = new_key(files.key);
  const Certificate certificate = make_certificate({std::string(to_string(role)), name}, *key, &ca,
                                                   ca_key, bounded, files.certificate);
  const std::string permissions = permissions_document(role, subject_of(*certificate), domain,
                                                       bounded.not_before, bounded.not_after);
  write_private_key(*key, files.key);
  write_certificate(*certificate, files.certificate);
  write_document(signed_document(permissions, ca, ca_key, files.permissions), files.permissions);
}

}  // namespace

Validity valid_for(std::chrono::days days) {
  const auto now = SystemClock::now();
  return {now - std::chrono::hours(1), now + days};
}

void create_security_directory(const std::filesystem::path& directory, int domain,
                               const Validity& identities) {
  make_directory(directory);
  const SecurityFiles master = security_files(directory, SecurityRole::master);
  const std::filesystem::path ca_key_path = ca_key_file(directory);
  const PrivateKey ca_key = new_key(ca_key_path);
  const Validity ca_validity{identities.not_before,
                             std::max(identities.not_after, SystemClock::now() + ca_lifetime)};
  const Certificate ca =
      make_certificate({"ca", "evocpg CA"}, *ca_key, nullptr, *ca_key, ca_validity, master.ca);
  // The key first: a directory that already holds a CA is refused before anything changes.
  write_private_key(*ca_key, ca_key_path);
  write_certificate(*ca, master.ca);
  write_document(signed_document(governance_document(domain), *ca, *ca_key, master.governance),
                 master.governance);
  for (const SecurityRole role : {SecurityRole::master, SecurityRole::worker}) {
    write_identity(directory, role, std::string(to_string(role)), domain, identities, *ca, *ca_key);
  }
}

void issue_identity(const std::filesystem::path& ca_directory, SecurityRole role,
                    const std::string& name, const std::filesystem::path& out,
                    const Validity& validity) {
  require_name(name);
  const SecurityFiles source = security_files(ca_directory, role);
  const Certificate ca = read_certificate(source.ca);
  require_valid_now(*ca, source.ca);
  const PrivateKey ca_key = read_private_key(ca_key_file(ca_directory));
  if (X509_check_private_key(ca.get(), ca_key.get()) != 1) {
    openssl_errors();
    throw SecurityError(ca_key_file(ca_directory),
                        "is not the key of the CA certificate " + source.ca.string());
  }
  const std::string governance = verified_document(source.governance, *ca, source.ca);
  const auto rules = element_texts(governance, "domains");
  const auto domains = rules.empty() ? rules : element_texts(rules.front(), "id");
  if (domains.empty()) {
    throw SecurityError(source.governance, "names no domain id an identity could be issued for");
  }
  const int domain = std::stoi(domains.front());
  make_directory(out);
  const SecurityFiles target = security_files(out, role);
  if (!std::filesystem::equivalent(out, ca_directory)) {
    write_document(read_text_file(source.ca), target.ca);
    write_document(read_text_file(source.governance), target.governance);
  }
  write_identity(out, role, name, domain, validity, *ca, *ca_key);
}

}  // namespace evocpg::dds
