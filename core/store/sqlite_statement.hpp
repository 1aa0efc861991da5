#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/store/sqlite_database.hpp"

struct sqlite3_stmt;

namespace evocpg::store::sqlite {

// A prepared statement, finalized when it goes away. Parameters are numbered from 1 and
// columns from 0, as in the C API; reset() makes it ready to run again with new bindings.
class Statement {
 public:
  enum class Type { integer, real, text, blob, null };

  Statement(const Database& database, std::string_view sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int index, double value);  // NaN is stored as NULL (SQLite has no NaN)
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, std::string_view text);
  Statement& bind_null(int index);

  // Advances to the next row; false when there are no more. Throws Error on failure.
  bool step();
  // Runs a statement that returns no rows, then resets it for the next use.
  void run();
  void reset();

  Type type(int column) const;  // the stored value's type, before any conversion
  bool is_null(int column) const;
  double real(int column) const;  // NULL reads as NaN
  std::int64_t integer(int column) const;
  std::string text(int column) const;

 private:
  const Database* database_;
  sqlite3_stmt* statement_ = nullptr;
};

}  // namespace evocpg::store::sqlite
