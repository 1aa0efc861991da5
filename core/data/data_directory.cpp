#include "core/data/data_directory.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "core/data/program_location.hpp"

namespace evocpg {

namespace {

const std::filesystem::path kModelInDataDirectory = "sim/models/hsr_ix.urdf";

bool holds_data(const std::filesystem::path& directory) {
  std::error_code ignored;
  return std::filesystem::is_regular_file(directory / kModelInDataDirectory, ignored);
}

}  // namespace

std::filesystem::path data_directory() {
  if (const char* chosen = std::getenv("EVOCPG_DATA_DIR"); chosen != nullptr && *chosen != '\0') {
    if (!holds_data(chosen)) {
      throw std::runtime_error(std::string("EVOCPG_DATA_DIR=") + chosen + " holds no " +
                               kModelInDataDirectory.string());
    }
    return chosen;
  }
  const std::filesystem::path executable = detail::running_executable();
  std::vector<std::filesystem::path> candidates;
  if (!executable.empty()) {
    // An installed program: <prefix>/bin/evocpg beside <prefix>/share/evocpg.
    candidates.push_back(executable.parent_path().parent_path() / "share/evocpg");
    // The build tree's programs (tests, benchmarks, a developer's evocpg) read the sources
    // they were built from, even where an installed evocpg exists too.
    if (detail::lies_under(executable, EVOCPG_BINARY_DIR))
      candidates.emplace_back(EVOCPG_SOURCE_DIR);
  }
  // A user's program linking the installed libraries: the prefix evocpg was configured for,
  // then the Debian package's; last, the tree it was built from.
  candidates.emplace_back(EVOCPG_INSTALLED_DATA_DIR);
  candidates.emplace_back(EVOCPG_PACKAGE_DATA_DIR);
  candidates.emplace_back(EVOCPG_SOURCE_DIR);
  return detail::first_directory_holding(
      candidates, kModelInDataDirectory,
      "evocpg's data directory (with " + kModelInDataDirectory.string() + ")", "EVOCPG_DATA_DIR");
}

std::filesystem::path builtin_robot_model() {
  return data_directory() / kModelInDataDirectory;
}

}  // namespace evocpg
