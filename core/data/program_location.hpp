#pragma once

#include <filesystem>

namespace evocpg::detail {

// The program running, from /proc/self/exe; empty where that cannot be read.
std::filesystem::path running_executable();

// Whether `path` is `directory` or lies below it, `directory` taken as it resolves.
bool lies_under(const std::filesystem::path& path, const std::filesystem::path& directory);

}  // namespace evocpg::detail
