#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace evocpg::dds {

// A DDS Security file that cannot be used (missing, unreadable, expired, signed or issued by
// another CA, a key of another certificate): bad input, named by its file, like a config error.
class SecurityError : public std::runtime_error {
 public:
  SecurityError(const std::filesystem::path& file, const std::string& problem)
      : std::runtime_error(file.string() + ": " + problem), file_(file) {}

  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

}  // namespace evocpg::dds
