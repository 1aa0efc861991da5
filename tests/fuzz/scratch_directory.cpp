#include "tests/fuzz/scratch_directory.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <string>

namespace evocpg::fuzz {

namespace {

// SQLite syncs its files on every commit: on a disk that alone would bound a harness to a few
// executions a second.
std::filesystem::path memory_backed_temp() {
  const std::filesystem::path shared_memory = "/dev/shm";
  std::error_code error;
  if (std::filesystem::is_directory(shared_memory, error)) return shared_memory;
  return std::filesystem::temp_directory_path();
}

class OwnedDirectory {
 public:
  OwnedDirectory() : path_(memory_backed_temp() / ("evocpg-fuzz-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~OwnedDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  OwnedDirectory(const OwnedDirectory&) = delete;
  OwnedDirectory& operator=(const OwnedDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace

const std::filesystem::path& scratch_directory() {
  static const OwnedDirectory directory;
  return directory.path();
}

void write_bytes(const std::filesystem::path& file, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace evocpg::fuzz
