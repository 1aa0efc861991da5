#include "core/store/store_checksums.hpp"

#include <array>
#include <bit>
#include <string_view>

#include "core/store/store_schema.hpp"

namespace evocpg::store {

namespace {

std::array<unsigned char, 8> big_endian(std::uint64_t value) {
  std::array<unsigned char, 8> bytes{};
  for (int i = 7; i >= 0; --i, value >>= 8) bytes[static_cast<std::size_t>(i)] = value & 0xff;
  return bytes;
}

}  // namespace

void RowChecksum::add_bytes(const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    state_ ^= bytes[i];
    state_ *= 0x100000001b3ULL;
  }
}

void RowChecksum::add_row(const sqlite::Statement& row, int columns) {
  for (int column = 0; column < columns; ++column) {
    // The type is read first: fetching a value may convert it.
    const sqlite::Statement::Type type = row.type(column);
    const auto tag = static_cast<unsigned char>(type);
    add_bytes(&tag, 1);
    std::array<unsigned char, 8> bytes{};
    switch (type) {
      case sqlite::Statement::Type::integer:
        bytes = big_endian(static_cast<std::uint64_t>(row.integer(column)));
        add_bytes(bytes.data(), bytes.size());
        break;
      case sqlite::Statement::Type::real:
        bytes = big_endian(std::bit_cast<std::uint64_t>(row.real(column)));
        add_bytes(bytes.data(), bytes.size());
        break;
      case sqlite::Statement::Type::text:
      case sqlite::Statement::Type::blob: {
        const std::string text = row.text(column);
        bytes = big_endian(text.size());
        add_bytes(bytes.data(), bytes.size());
        add_bytes(text.data(), text.size());
        break;
      }
      case sqlite::Statement::Type::null:
        break;
    }
  }
}

std::string RowChecksum::hex() const {
  static constexpr char digits[] = "0123456789abcdef";
  std::string text;
  for (const unsigned char byte : big_endian(state_)) {
    text += digits[byte >> 4];
    text += digits[byte & 0xf];
  }
  return text;
}

std::string generation_checksum(const sqlite::Database& database, std::int64_t generation,
                                int schema_version) {
  RowChecksum checksum;
  const Columns columns = generation_columns(schema_version);
  sqlite::Statement row(database,
                        "SELECT " + columns.names + " FROM generations WHERE generation = ?");
  row.bind(1, generation);
  while (row.step()) checksum.add_row(row, columns.count);
  sqlite::Statement evaluations(database, std::string("SELECT ") + evaluation_columns +
                                              " FROM evaluations WHERE generation = ? "
                                              "ORDER BY candidate");
  evaluations.bind(1, generation);
  while (evaluations.step()) checksum.add_row(evaluations, evaluation_column_count);
  return checksum.hex();
}

std::string run_checksum(const sqlite::Database& database, int schema_version) {
  RowChecksum checksum;
  const Columns columns = run_columns(schema_version);
  sqlite::Statement row(database, "SELECT " + columns.names + " FROM run");
  while (row.step()) checksum.add_row(row, columns.count);
  return checksum.hex();
}

std::string state_checksum(const sqlite::Database& database, std::int64_t generation) {
  RowChecksum checksum;
  sqlite::Statement row(database, std::string("SELECT ") + state_columns +
                                      " FROM optimizer_states WHERE generation = ?");
  row.bind(1, generation);
  while (row.step()) checksum.add_row(row, state_column_count);
  return checksum.hex();
}

}  // namespace evocpg::store
