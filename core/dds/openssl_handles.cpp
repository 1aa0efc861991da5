#include "core/dds/openssl_handles.hpp"

#include <fcntl.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/dds/security_error.hpp"

namespace evocpg::dds {

std::string openssl_errors() {
  std::string text;
  while (const unsigned long code = ERR_get_error()) {
    char line[256];
    ERR_error_string_n(code, line, sizeof line);
    if (!text.empty()) text += "; ";
    text += line;
  }
  return text;
}

Bio memory_reader(std::string_view text) {
  return Bio(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
}

Bio memory_writer() {
  return Bio(BIO_new(BIO_s_mem()));
}

std::string text_of(BIO* memory) {
  char* data = nullptr;
  const long size = BIO_get_mem_data(memory, &data);
  return std::string(data, static_cast<std::size_t>(size));
}

std::string read_text_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SecurityError(file, std::string("cannot be read: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_new_file(const std::filesystem::path& file, std::string_view text,
                    std::filesystem::perms permissions) {
  // O_EXCL: an existing file (a CA's key above all) is never replaced.
  const int descriptor = open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL,
                              static_cast<mode_t>(permissions & std::filesystem::perms::mask));
  if (descriptor < 0) {
    throw SecurityError(file, std::string("cannot be created: ") + std::strerror(errno));
  }
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = write(descriptor, text.data() + written, text.size() - written);
    if (n < 0) {
      const int error = errno;
      close(descriptor);
      throw SecurityError(file, std::string("cannot be written: ") + std::strerror(error));
    }
    written += static_cast<std::size_t>(n);
  }
  if (close(descriptor) != 0) {
    throw SecurityError(file, std::string("cannot be written: ") + std::strerror(errno));
  }
}

std::string subject_of(const X509& certificate) {
  const Bio out = memory_writer();
  X509_NAME_print_ex(out.get(), X509_get_subject_name(&certificate), 0, XN_FLAG_RFC2253);
  return text_of(out.get());
}

std::string not_after_of(const X509& certificate) {
  const Bio out = memory_writer();
  ASN1_TIME_print(out.get(), X509_get0_notAfter(&certificate));
  return text_of(out.get());
}

Certificate read_certificate(const std::filesystem::path& file) {
  const std::string pem = read_text_file(file);
  const Bio in = memory_reader(pem);
  Certificate certificate(PEM_read_bio_X509(in.get(), nullptr, nullptr, nullptr));
  if (!certificate) {
    throw SecurityError(file, "holds no PEM certificate (" + openssl_errors() + ")");
  }
  return certificate;
}

PrivateKey read_private_key(const std::filesystem::path& file) {
  const std::string pem = read_text_file(file);
  const Bio in = memory_reader(pem);
  // An empty passphrase: keys are written unencrypted, and an encrypted one must not prompt.
  char empty[] = "";
  PrivateKey key(PEM_read_bio_PrivateKey(in.get(), nullptr, nullptr, empty));
  if (!key)
    throw SecurityError(file, "holds no unencrypted PEM private key (" + openssl_errors() + ")");
  return key;
}

void write_certificate(const X509& certificate, const std::filesystem::path& file) {
  const Bio out = memory_writer();
  if (PEM_write_bio_X509(out.get(), const_cast<X509*>(&certificate)) != 1) {
    throw SecurityError(file, "cannot encode the certificate (" + openssl_errors() + ")");
  }
  using std::filesystem::perms;
  write_new_file(file, text_of(out.get()),
                 perms::owner_read | perms::owner_write | perms::group_read | perms::others_read);
}

void write_private_key(const EVP_PKEY& key, const std::filesystem::path& file) {
  const Bio out = memory_writer();
  if (PEM_write_bio_PrivateKey(out.get(), const_cast<EVP_PKEY*>(&key), nullptr, nullptr, 0, nullptr,
                               nullptr) != 1) {
    throw SecurityError(file, "cannot encode the private key (" + openssl_errors() + ")");
  }
  using std::filesystem::perms;
  write_new_file(file, text_of(out.get()), perms::owner_read | perms::owner_write);
}

}  // namespace evocpg::dds
