#include "core/store/sqlite_transaction.hpp"

namespace evocpg::store::sqlite {

Transaction::Transaction(Database& database) : database_(&database) {
  database_->execute("BEGIN IMMEDIATE");
}

Transaction::~Transaction() {
  if (!open_) return;
  try {
    database_->execute("ROLLBACK");
  } catch (const Error&) {
    // Nothing more can be done from a destructor; SQLite rolls back on close anyway.
  }
}

void Transaction::commit() {
  database_->execute("COMMIT");
  open_ = false;
}

}  // namespace evocpg::store::sqlite
