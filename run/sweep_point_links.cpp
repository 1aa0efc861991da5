#include "run/sweep_point_links.hpp"

#include <spdlog/spdlog.h>

#include <system_error>

namespace evocpg {

namespace {

// NAME_MAX of Linux's file systems, in bytes.
constexpr std::size_t kLongestFileName = 255;

}  // namespace

std::optional<std::string> sweep_point_link_name(
    const std::vector<std::pair<std::string, std::string>>& values) {
  std::string name;
  for (const auto& [path, value] : values) {
    name += (name.empty() ? "" : ",") + path + "=";
    for (const char c : value) {
      if (c == '/') {
        name += "%2F";
      } else if (c == '%') {
        name += "%25";
      } else if (c == '\0') {
        name += "%00";
      } else {
        name += c;
      }
    }
  }
  if (name.size() > kLongestFileName) return std::nullopt;
  return name;
}

void link_sweep_point(const std::filesystem::path& sweep_directory, const std::string& run_name,
                      const std::vector<std::pair<std::string, std::string>>& values) {
  namespace fs = std::filesystem;
  const std::optional<std::string> name = sweep_point_link_name(values);
  if (!name) {
    spdlog::warn("{}: point {} has no link named by its values: they are longer than a file name",
                 sweep_directory.string(), run_name);
    return;
  }
  const fs::path link = sweep_directory / *name;
  std::error_code error;
  const fs::file_status found = fs::symlink_status(link, error);
  if (fs::is_symlink(found)) {
    if (fs::read_symlink(link, error) == fs::path(run_name) && !error) return;
  } else if (fs::exists(found)) {
    return;  // not ours to replace
  }
  // Made beside it and renamed over it, so that the name never leads to a half-made link.
  const fs::path made = sweep_directory / ("." + run_name + ".link");
  fs::remove(made, error);
  error.clear();
  fs::create_symlink(run_name, made, error);
  if (!error) fs::rename(made, link, error);
  if (error) {
    std::error_code ignored;
    fs::remove(made, ignored);
    spdlog::warn("{}: cannot link {} to point {}: {}", sweep_directory.string(), *name, run_name,
                 error.message());
  }
}

}  // namespace evocpg
