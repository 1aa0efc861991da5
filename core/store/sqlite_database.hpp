#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

struct sqlite3;

namespace evocpg::store::sqlite {

// A failure the SQLite library reported, with its extended result code so callers can tell
// a damaged file (SQLITE_CORRUPT, SQLITE_NOTADB) from a full disk.
class Error : public std::runtime_error {
 public:
  Error(int code, const std::string& what);
  int code() const { return code_; }
  // True for the codes that mean "this file is not (or no longer) a valid database".
  bool is_damage() const;

 private:
  int code_;
};

// One connection to a database file; closed when it goes away.
class Database {
 public:
  enum class Mode { read_only, read_write, create };

  Database(const std::filesystem::path& file, Mode mode);
  // Read-only, with URI query parameters (such as "immutable=1" or "readonly_shm=1").
  static Database read_only(const std::filesystem::path& file, const std::string& parameters);
  ~Database();
  Database(Database&& other) noexcept;
  Database& operator=(Database&& other) noexcept;
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  // Runs one or more statements that return no rows.
  void execute(const std::string& sql);
  sqlite3* handle() const { return db_; }
  const std::filesystem::path& file() const { return file_; }

  // Throws Error for a result code other than SQLITE_OK/ROW/DONE, with the connection's message.
  void check(int code, const std::string& doing) const;

 private:
  Database(const std::string& name, int flags, const std::filesystem::path& file);
  void close() noexcept;

  sqlite3* db_ = nullptr;
  std::filesystem::path file_;
};

}  // namespace evocpg::store::sqlite
