#include "core/dds/security_check.hpp"

#include <openssl/pkcs7.h>
#include <openssl/x509_vfy.h>

#include <algorithm>
#include <chrono>

#include "core/dds/openssl_handles.hpp"
#include "core/dds/security_documents.hpp"
#include "core/dds/security_error.hpp"

namespace evocpg::dds {

namespace {

void require_issued_by(X509& certificate, X509& ca, const std::filesystem::path& file,
                       const std::filesystem::path& ca_file) {
  const CertificateStore store(X509_STORE_new());
  const StoreContext context(X509_STORE_CTX_new());
  if (!store || !context || X509_STORE_add_cert(store.get(), &ca) != 1 ||
      X509_STORE_CTX_init(context.get(), store.get(), &certificate, nullptr) != 1) {
    throw SecurityError(file, "cannot be verified (" + openssl_errors() + ")");
  }
  if (X509_verify_cert(context.get()) == 1) return;
  const int error = X509_STORE_CTX_get_error(context.get());
  openssl_errors();
  if (error == X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT_LOCALLY ||
      error == X509_V_ERR_DEPTH_ZERO_SELF_SIGNED_CERT ||
      error == X509_V_ERR_CERT_SIGNATURE_FAILURE) {
    throw SecurityError(file, "was not issued by the CA of " + ca_file.string());
  }
  throw SecurityError(file, std::string("is not a valid certificate of the CA of ") +
                                ca_file.string() + ": " + X509_verify_cert_error_string(error));
}

void require_domain(const std::string& document, int domain, const std::filesystem::path& file) {
  if (covers_domain(document, domain)) return;
  throw SecurityError(file, "covers DDS domain " + covered_domains(document) + ", not domain " +
                                std::to_string(domain) +
                                " (evocpg security init makes a set for one domain)");
}

// The permissions' grant names the certificate's subject and holds now.
void require_grant(const std::string& permissions, const X509& certificate,
                   const std::filesystem::path& file,
                   const std::filesystem::path& certificate_file) {
  const std::string subject = subject_of(certificate);
  const auto subjects = element_texts(permissions, "subject_name");
  if (std::find(subjects.begin(), subjects.end(), subject) == subjects.end()) {
    throw SecurityError(file, "grants nothing to " + subject + ", the subject of " +
                                  certificate_file.string() + " (it belongs to another identity)");
  }
  const auto now = std::chrono::system_clock::now();
  for (const std::string& limit : element_texts(permissions, "not_after")) {
    const auto until = parse_xml_date(limit);
    if (!until || *until <= now) throw SecurityError(file, "expired on " + limit);
  }
  for (const std::string& limit : element_texts(permissions, "not_before")) {
    const auto from = parse_xml_date(limit);
    if (!from || *from > now) throw SecurityError(file, "is not valid before " + limit);
  }
}

}  // namespace

void require_valid_now(const X509& certificate, const std::filesystem::path& file) {
  if (X509_cmp_current_time(X509_get0_notBefore(&certificate)) > 0) {
    throw SecurityError(file, "the certificate is not valid yet");
  }
  if (X509_cmp_current_time(X509_get0_notAfter(&certificate)) < 0) {
    throw SecurityError(file, "the certificate expired on " + not_after_of(certificate));
  }
}

std::string verified_document(const std::filesystem::path& file, X509& ca,
                              const std::filesystem::path& ca_file) {
  const std::string text = read_text_file(file);
  const Bio in = memory_reader(text);
  BIO* content_raw = nullptr;
  const Pkcs7 signed_data(SMIME_read_PKCS7(in.get(), &content_raw));
  const Bio content(content_raw);
  if (!signed_data || !content) {
    throw SecurityError(file, "is not an S/MIME signed document (" + openssl_errors() + ")");
  }
  const CertificateStore store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), &ca);
  const Bio document = memory_writer();
  // As Cyclone's access control verifies it (PKCS7_TEXT: the signed part is text/plain).
  if (PKCS7_verify(signed_data.get(), nullptr, store.get(), content.get(), document.get(),
                   PKCS7_TEXT) != 1) {
    openssl_errors();
    throw SecurityError(file, "is not signed by the CA of " + ca_file.string());
  }
  return text_of(document.get());
}

void check_security_files(const SecurityFiles& files, int domain) {
  const Certificate ca = read_certificate(files.ca);
  require_valid_now(*ca, files.ca);
  const Certificate certificate = read_certificate(files.certificate);
  require_valid_now(*certificate, files.certificate);
  require_issued_by(*certificate, *ca, files.certificate, files.ca);
  const PrivateKey key = read_private_key(files.key);
  if (X509_check_private_key(certificate.get(), key.get()) != 1) {
    openssl_errors();
    throw SecurityError(files.key,
                        "is not the key of the certificate " + files.certificate.string());
  }
  require_domain(verified_document(files.governance, *ca, files.ca), domain, files.governance);
  const std::string permissions = verified_document(files.permissions, *ca, files.ca);
  require_domain(permissions, domain, files.permissions);
  require_grant(permissions, *certificate, files.permissions, files.certificate);
}

}  // namespace evocpg::dds
