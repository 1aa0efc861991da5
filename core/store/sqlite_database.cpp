#include "core/store/sqlite_database.hpp"

#include <sqlite3.h>

#include <utility>

namespace evocpg::store::sqlite {

Error::Error(int code, const std::string& what) : std::runtime_error(what), code_(code) {}

bool Error::is_damage() const {
  const int primary = code_ & 0xff;
  return primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB || primary == SQLITE_FORMAT ||
         code_ == SQLITE_IOERR_SHORT_READ;
}

Database::Database(const std::filesystem::path& file, Mode mode) : file_(file) {
  int flags = SQLITE_OPEN_NOMUTEX;
  switch (mode) {
    case Mode::read_only:
      flags |= SQLITE_OPEN_READONLY;
      break;
    case Mode::read_write:
      flags |= SQLITE_OPEN_READWRITE;
      break;
    case Mode::create:
      flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
      break;
  }
  const int code = sqlite3_open_v2(file.c_str(), &db_, flags, nullptr);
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
