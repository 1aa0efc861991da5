#include "core/store/read_only_store.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <string>
#include <string_view>

#include "core/store/bad_store_error.hpp"

namespace evocpg::store {

namespace {

namespace fs = std::filesystem;

// The 100-byte database header says whether this is an SQLite file and its journal mode
// (bytes 18 and 19: 1 rollback journal, 2 WAL), which decides how it can be read unchanged.
void check_header(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw BadStoreError(file.string() + ": cannot read: " + std::strerror(errno));
  std::array<unsigned char, 100> header{};
  const ssize_t got = ::read(fd, header.data(), header.size());
  const int read_error = errno;
  ::close(fd);
  if (got < 0) throw BadStoreError(file.string() + ": cannot read: " + std::strerror(read_error));
  constexpr std::string_view magic{"SQLite format 3\0", 16};
  if (got < static_cast<ssize_t>(header.size()) ||
      std::string_view(reinterpret_cast<const char*>(header.data()), magic.size()) != magic) {
    throw BadStoreError(file.string() + ": damaged run store: not an SQLite database");
  }
  if (header[18] == 1 && header[19] == 1) {
    throw BadStoreError(file.string() +
                        ": the store was switched to a rollback journal (journal_mode=DELETE); "
                        "evocpg keeps its stores in WAL mode: run `sqlite3 " +
                        file.string() + " 'PRAGMA journal_mode=WAL'` to restore it");
  }
  if (header[18] != 2 || header[19] != 2) {
    throw BadStoreError(file.string() + ": damaged run store: header bytes 18-19 are " +
                        std::to_string(header[18]) + ", " + std::to_string(header[19]) +
                        " (2, 2 in WAL mode)");
  }
}

std::optional<struct stat> status_of(const fs::path& file) {
  struct stat status {};
  if (::stat(file.c_str(), &status) != 0) return std::nullopt;
  return status;
}

bool same_file_state(const struct stat& a, const struct stat& b) {
  return a.st_ino == b.st_ino && a.st_dev == b.st_dev && a.st_size == b.st_size &&
         a.st_mtim.tv_sec == b.st_mtim.tv_sec && a.st_mtim.tv_nsec == b.st_mtim.tv_nsec &&
         a.st_ctim.tv_sec == b.st_ctim.tv_sec && a.st_ctim.tv_nsec == b.st_ctim.tv_nsec;
}

fs::path wal_of(const fs::path& file) {
  return file.string() + "-wal";
}
fs::path shm_of(const fs::path& file) {
  return file.string() + "-shm";
}

// A -wal of no more than its 32-byte header holds no transaction (SQLite writes the header
// before the first frame, and a killed writer may leave it, or an empty file, behind): the
// database file alone is then the whole store. readonly_shm cannot read such a -wal beside a
// -shm its writer never filled in: the salts never match and SQLite gives up with "locking
// protocol".
constexpr std::uintmax_t wal_header_bytes = 32;

bool holds_frames(const fs::path& wal) {
  std::error_code error;
  const std::uintmax_t size = fs::file_size(wal, error);
  return !error && size > wal_header_bytes;
}

fs::path make_private_directory() {
  std::string pattern = (fs::temp_directory_path() / "evocpg-store-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) {
    throw std::runtime_error("cannot create a directory for a copy of the store: " +
                             std::string(std::strerror(errno)));
  }
  return pattern;
}

}  // namespace

ReadOnlyStore::ReadOnlyStore(const fs::path& file) : file_(file) {
  check_header(file_);
  std::error_code error;
  const bool wal_holds_frames = holds_frames(wal_of(file_));
  const bool has_shm = fs::exists(shm_of(file_), error);
  try {
    if (wal_holds_frames && has_shm) {
      database_.emplace(sqlite::Database::read_only(file_, "readonly_shm=1"));
    } else if (wal_holds_frames) {
      // Only a dead writer leaves a -wal without a -shm: a live one keeps both.
      private_copy_ = make_private_directory();
      const fs::path copy = private_copy_ / file_.filename();
      fs::copy_file(file_, copy);
      fs::copy_file(wal_of(file_), wal_of(copy));
      database_.emplace(copy, sqlite::Database::Mode::read_write);
    } else {
      unlocked_at_open_ = status_of(file_);
      database_.emplace(sqlite::Database::read_only(file_, "immutable=1"));
    }
  } catch (const fs::filesystem_error& e) {
    if (!private_copy_.empty()) fs::remove_all(private_copy_, error);
    throw BadStoreError(file_.string() + ": cannot read: " + e.code().message());
  } catch (const sqlite::Error& e) {
    if (!private_copy_.empty()) fs::remove_all(private_copy_, error);
    throw BadStoreError(std::string("damaged run store: ") + e.what());
  }
}

ReadOnlyStore::~ReadOnlyStore() {
  database_.reset();
  std::error_code error;
  if (!private_copy_.empty()) fs::remove_all(private_copy_, error);
}

bool ReadOnlyStore::unchanged_since_open() const {
  if (!unlocked_at_open_) return true;
  // A writer puts its first frame in the -wal before it changes the file, and changes the
  // file's times when it does.
  if (holds_frames(wal_of(file_))) return false;
  const std::optional<struct stat> now = status_of(file_);
  return now && same_file_state(*now, *unlocked_at_open_);
}

}  // namespace evocpg::store
