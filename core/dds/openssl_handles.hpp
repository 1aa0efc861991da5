#pragma once

#include <openssl/bio.h>
#include <openssl/evp.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace evocpg::dds {

// OpenSSL objects owned by unique_ptr, each freed by its own function.
template <class T, void (*Free)(T*)>
struct OpenSslFree {
  void operator()(T* object) const { Free(object); }
};
using Bio = std::unique_ptr<BIO, OpenSslFree<BIO, BIO_free_all>>;
using Certificate = std::unique_ptr<X509, OpenSslFree<X509, X509_free>>;
using PrivateKey = std::unique_ptr<EVP_PKEY, OpenSslFree<EVP_PKEY, EVP_PKEY_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, OpenSslFree<PKCS7, PKCS7_free>>;
using CertificateStore = std::unique_ptr<X509_STORE, OpenSslFree<X509_STORE, X509_STORE_free>>;
using StoreContext =
    std::unique_ptr<X509_STORE_CTX, OpenSslFree<X509_STORE_CTX, X509_STORE_CTX_free>>;

// What OpenSSL's error queue says (and empties it), or "" when it holds nothing.
std::string openssl_errors();

// A memory BIO reading `text`, and everything a memory BIO holds as text.
Bio memory_reader(std::string_view text);
Bio memory_writer();
std::string text_of(BIO* memory);

// PEM files; each read throws SecurityError naming the file when it is missing, unreadable or
// holds no such PEM object. Keys are written readable by their owner only.
Certificate read_certificate(const std::filesystem::path& file);
PrivateKey read_private_key(const std::filesystem::path& file);
void write_certificate(const X509& certificate, const std::filesystem::path& file);
void write_private_key(const EVP_PKEY& key, const std::filesystem::path& file);

// A certificate's subject as DDS Security's access control writes it (RFC 2253:
// "CN=worker,OU=worker,O=evocpg"), and its end of validity as text ("Jan 31 12:00:00 2025 GMT").
std::string subject_of(const X509& certificate);
std::string not_after_of(const X509& certificate);

// A whole text file (SecurityError naming it when it cannot be read), and one written anew
// (refused when it exists, so no CA or key is ever overwritten).
std::string read_text_file(const std::filesystem::path& file);
void write_new_file(const std::filesystem::path& file, std::string_view text,
                    std::filesystem::perms permissions);

}  // namespace evocpg::dds
