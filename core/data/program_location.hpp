#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace evocpg::detail {

// The program running, from /proc/self/exe; empty where that cannot be read.
std::filesystem::path running_executable();

// Whether `path` is `directory` or lies below it, `directory` taken as it resolves.
bool lies_under(const std::filesystem::path& path, const std::filesystem::path& directory);

// The first of `directories` that holds `file`. Throws std::runtime_error "<what> is in none of
// <directories>; set <variable>" when none does.
std::filesystem::path first_directory_holding(const std::vector<std::filesystem::path>& directories,
                                              const std::filesystem::path& file,
                                              const std::string& what, const std::string& variable);

}  // namespace evocpg::detail
