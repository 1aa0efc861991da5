#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/store/sqlite_database.hpp"
#include "core/store/sqlite_statement.hpp"

namespace evocpg::store {

// FNV-1a (64 bits) over rows as SQLite returns them: each value's type, then its bytes (an
// integer's 8 bytes, a real's IEEE bits, a text's length and bytes). Every step of FNV-1a is
// a bijection of its state, so a change of any one value of equal length always changes the
// checksum, and any other change does but with a chance of 2^-64.
class RowChecksum {
 public:
  // Columns 0 .. columns-1 of the statement's current row.
  void add_row(const sqlite::Statement& row, int columns);
  // Bytes as they are, for a digest of anything else (a file, a run's history).
  void add_bytes(std::string_view bytes) { add_bytes(bytes.data(), bytes.size()); }
  std::string hex() const;

 private:
  void add_bytes(const void* data, std::size_t size);

  std::uint64_t state_ = 0xcbf29ce484222325ULL;
};

// The checksum of a generation: its row in `generations` (all but the checksum; the timing
// columns too in a store of `schema_version` that has them), then its evaluations' rows in
// candidate order. Written at commit, verified on every read.
std::string generation_checksum(const sqlite::Database& database, std::int64_t generation,
                                int schema_version);
// The checksum of the run record (all its columns but the checksum).
std::string run_checksum(const sqlite::Database& database, int schema_version);
// The checksum of a stored optimiser state (schema 4 on): its generation and state.
std::string state_checksum(const sqlite::Database& database, std::int64_t generation);

}  // namespace evocpg::store
