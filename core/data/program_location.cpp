#include "core/data/program_location.hpp"

#include <algorithm>
#include <stdexcept>
#include <system_error>

namespace evocpg::detail {

std::filesystem::path running_executable() {
  std::error_code error;
  std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : executable;
}

bool lies_under(const std::filesystem::path& path, const std::filesystem::path& directory) {
  std::error_code error;
  const std::filesystem::path root = std::filesystem::weakly_canonical(directory, error);
  if (error || root.empty()) return false;
  const auto mismatch = std::mismatch(root.begin(), root.end(), path.begin(), path.end());
  return mismatch.first == root.end();
}

std::filesystem::path first_directory_holding(const std::vector<std::filesystem::path>& directories,
                                              const std::filesystem::path& file,
                                              const std::string& what,
                                              const std::string& variable) {
  std::string looked_at;
  for (const std::filesystem::path& directory : directories) {
    std::error_code ignored;
    if (std::filesystem::is_regular_file(directory / file, ignored)) return directory;
    looked_at += (looked_at.empty() ? "" : ", ") + directory.string();
  }
  throw std::runtime_error(what + " is in none of " + looked_at + "; set " + variable);
}

}  // namespace evocpg::detail
