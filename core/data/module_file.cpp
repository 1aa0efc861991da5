#include "core/data/module_file.hpp"

#include <cstdlib>
#include <vector>

#include "core/data/program_location.hpp"

namespace evocpg {

std::filesystem::path module_file(const std::string& file) {
  std::vector<std::filesystem::path> directories;
  if (const char* chosen = std::getenv("EVOCPG_MODULE_DIR"); chosen != nullptr && *chosen != '\0') {
    directories.emplace_back(chosen);
  } else {
    const std::filesystem::path executable = detail::running_executable();
    if (!executable.empty()) {
      directories.push_back(executable.parent_path().parent_path() / EVOCPG_MODULE_SUBDIR);
      if (detail::lies_under(executable, EVOCPG_BINARY_DIR)) {
        directories.emplace_back(EVOCPG_BUILD_MODULE_DIR);
      }
    }
    directories.emplace_back(EVOCPG_INSTALLED_MODULE_DIR);
    directories.emplace_back(EVOCPG_PACKAGE_MODULE_DIR);
  }
  return detail::first_directory_holding(directories, file, "evocpg's module " + file,
                                         "EVOCPG_MODULE_DIR") /
         file;
}

}  // namespace evocpg
