#pragma once

#include "core/store/sqlite_database.hpp"

namespace evocpg::store::sqlite {

// BEGIN IMMEDIATE on construction; rolled back when it goes away without commit(), so an
// exception halfway through a generation leaves the store as it was.
class Transaction {
 public:
  explicit Transaction(Database& database);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  void commit();

 private:
  Database* database_;
  bool open_ = true;
};

}  // namespace evocpg::store::sqlite
