#include "core/store/sqlite_statement.hpp"

#include <sqlite3.h>

#include <cmath>

namespace evocpg::store::sqlite {

Statement::Statement(const Database& database, std::string_view sql) : database_(&database) {
  database_->check(sqlite3_prepare_v2(database.handle(), sql.data(), static_cast<int>(sql.size()),
                                      &statement_, nullptr),
                   "preparing " + std::string(sql));
}

Statement::~Statement() {
  sqlite3_finalize(statement_);
}

Statement& Statement::bind(int index, double value) {
  if (std::isnan(value)) return bind_null(index);
  database_->check(sqlite3_bind_double(statement_, index, value), "binding a number");
  return *this;
}

Statement& Statement::bind(int index, std::int64_t value) {
  database_->check(sqlite3_bind_int64(statement_, index, value), "binding an integer");
  return *this;
}

Statement& Statement::bind(int index, std::string_view text) {
  database_->check(sqlite3_bind_text(statement_, index, text.data(), static_cast<int>(text.size()),
                                     SQLITE_TRANSIENT),
                   "binding a text");
  return *this;
}

Statement& Statement::bind_null(int index) {
  database_->check(sqlite3_bind_null(statement_, index), "binding NULL");
  return *this;
}

bool Statement::step() {
  const int code = sqlite3_step(statement_);
  database_->check(code, "running " + std::string(sqlite3_sql(statement_)));
  return code == SQLITE_ROW;
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(statement_);
  sqlite3_clear_bindings(statement_);
}

Statement::Type Statement::type(int column) const {
  switch (sqlite3_column_type(statement_, column)) {
    case SQLITE_INTEGER:
      return Type::integer;
    case SQLITE_FLOAT:
      return Type::real;
    case SQLITE_TEXT:
      return Type::text;
    case SQLITE_BLOB:
      return Type::blob;
    default:
      return Type::null;
  }
}

bool Statement::is_null(int column) const {
  return sqlite3_column_type(statement_, column) == SQLITE_NULL;
}

double Statement::real(int column) const {
  return is_null(column) ? NAN : sqlite3_column_double(statement_, column);
}

std::int64_t Statement::integer(int column) const {
  return sqlite3_column_int64(statement_, column);
}

std::string Statement::text(int column) const {
  const auto* bytes = sqlite3_column_text(statement_, column);
  if (!bytes) return {};
  return {reinterpret_cast<const char*>(bytes),
          static_cast<std::size_t>(sqlite3_column_bytes(statement_, column))};
}

}  // namespace evocpg::store::sqlite
