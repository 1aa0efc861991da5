#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>

namespace evocpg::fuzz {

// A directory of this process's own in memory (/dev/shm, else the temporary directory), for
// harnesses whose code under test reads files; removed when the process exits normally.
const std::filesystem::path& scratch_directory();

// Replaces `file` with exactly `size` bytes of `data`.
void write_bytes(const std::filesystem::path& file, const std::uint8_t* data, std::size_t size);

}  // namespace evocpg::fuzz
