#pragma once

#include <filesystem>
#include <string>

namespace evocpg {

// Writes `text` next to `file` and renames it over `file`, so a killed process leaves either
// the old file or the new one, never half of one. Throws std::runtime_error when the text
// could not be written.
void write_file_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace evocpg
