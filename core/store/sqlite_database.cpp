#include "core/store/sqlite_database.hpp"

#include <sqlite3.h>

#include <cctype>
#include <utility>

namespace evocpg::store::sqlite {

Error::Error(int code, const std::string& what) : std::runtime_error(what), code_(code) {}

bool Error::is_damage() const {
  const int primary = code_ & 0xff;
  return primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB || primary == SQLITE_FORMAT ||
         code_ == SQLITE_IOERR_SHORT_READ;
}

namespace {

int open_flags(Database::Mode mode) {
  switch (mode) {
    case Database::Mode::read_only:
      return SQLITE_OPEN_READONLY;
    case Database::Mode::read_write:
      return SQLITE_OPEN_READWRITE;
    case Database::Mode::create:
      return SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  }
  return SQLITE_OPEN_READONLY;
}

// A file: URI of an absolute path, every byte but unreserved ones and '/' percent-encoded.
std::string file_uri(const std::filesystem::path& file) {
  static constexpr char digits[] = "0123456789ABCDEF";
  std::string uri = "file:";
  for (const unsigned char c : std::filesystem::absolute(file).string()) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '.' || c == '_' || c == '~') {
      uri += static_cast<char>(c);
    } else {
      uri += '%';
      uri += digits[c >> 4];
      uri += digits[c & 0xf];
    }
  }
  return uri;
}

}  // namespace

Database::Database(const std::filesystem::path& file, Mode mode)
    : Database(file.string(), open_flags(mode), file) {}

Database Database::read_only(const std::filesystem::path& file, const std::string& parameters) {
  return Database(file_uri(file) + "?" + parameters, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, file);
}

Database::Database(const std::string& name, int flags, const std::filesystem::path& file)
    : file_(file) {
  const int code = sqlite3_open_v2(name.c_str(), &db_, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  if (code != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(code);
    close();
    throw Error(code, file.string() + ": cannot open: " + message);
  }
  sqlite3_extended_result_codes(db_, 1);
  // Another evocpg reading the store (show, export) holds its lock only briefly.
  sqlite3_busy_timeout(db_, 5000);
}

Database::~Database() {
  close();
}

Database::Database(Database&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)), file_(std::move(other.file_)) {}

Database& Database::operator=(Database&& other) noexcept {
  if (this != &other) {
    close();
    db_ = std::exchange(other.db_, nullptr);
    file_ = std::move(other.file_);
  }
  return *this;
}

void Database::close() noexcept {
  if (db_) sqlite3_close_v2(db_);
  db_ = nullptr;
}

void Database::execute(const std::string& sql) {
  char* message = nullptr;
  const int code = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message);
  if (code != SQLITE_OK) {
    const std::string text = message ? message : sqlite3_errstr(code);
    sqlite3_free(message);
    throw Error(sqlite3_extended_errcode(db_), file_.string() + ": " + text);
  }
}

void Database::check(int code, const std::string& doing) const {
  if (code == SQLITE_OK || code == SQLITE_ROW || code == SQLITE_DONE) return;
  throw Error(sqlite3_extended_errcode(db_),
              file_.string() + ": " + doing + ": " + sqlite3_errmsg(db_));
}

}  // namespace evocpg::store::sqlite
