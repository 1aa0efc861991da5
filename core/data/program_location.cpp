#include "core/data/program_location.hpp"

#include <algorithm>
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

}  // namespace evocpg::detail
