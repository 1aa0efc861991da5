#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace evocpg {

// The rows of an RFC 4180 file as CsvWriter writes them (quoted fields may hold commas, quotes
// and line breaks). Throws std::runtime_error naming the file when it cannot be read.
std::vector<std::vector<std::string>> read_csv_rows(const std::filesystem::path& file);

}  // namespace evocpg
