#include "core/store/run_reader.hpp"

#include "core/store/bad_store_error.hpp"
#include "core/store/read_only_store.hpp"
#include "core/store/sqlite_statement.hpp"
#include "core/store/store_schema.hpp"

namespace evocpg::store {

namespace {

// BEGIN (deferred): the snapshot is taken by the first read and kept until the end.
class ReadTransaction {
 public:
  explicit ReadTransaction(const sqlite::Database& database) : database_(database) {
    execute("BEGIN");
  }
  ~ReadTransaction() {
    try {
      execute("COMMIT");
    } catch (const sqlite::Error&) {
      // Nothing was written, and the connection closes right after.
    }
  }
  ReadTransaction(const ReadTransaction&) = delete;
  ReadTransaction& operator=(const ReadTransaction&) = delete;

 private:
  void execute(const char* sql) { sqlite::Statement(database_, sql).run(); }
  const sqlite::Database& database_;
};

}  // namespace

void read_run_snapshot(const std::filesystem::path& directory,
                       const std::function<void(const sqlite::Database&)>& read) {
  const std::filesystem::path file = store_file(directory);
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(file, error);
  if (error && status.type() != std::filesystem::file_type::not_found) {
    throw BadStoreError(file.string() + ": cannot read: " + error.message());
  }
  if (status.type() != std::filesystem::file_type::regular) {
    throw BadStoreError(directory.string() + ": no run here (" + file.filename().string() +
                        " not found)");
  }
  // A store read without locks is read again when a writer touched it meanwhile; the next
  // attempt finds the writer's -wal and reads under its locks.
  constexpr int attempts = 4;
  for (int attempt = 1;; ++attempt) {
    const ReadOnlyStore store(file);
    try {
      {
        const ReadTransaction transaction(store.database());
        read(store.database());
      }
      if (store.unchanged_since_open()) return;
    } catch (const BadStoreError&) {
      if (store.unchanged_since_open()) throw;
    }
    if (attempt == attempts) {
      throw std::runtime_error(file.string() + ": changed by a writer during each of " +
                               std::to_string(attempts) + " reads");
    }
  }
}

RecentContents read_recent_generations(const std::filesystem::path& directory, int generations,
                                       StoredValues values) {
  RecentContents contents;
  read_run_snapshot(directory, [&](const sqlite::Database& database) {
    contents = read_recent_contents(database, generations, values);
  });
  return contents;
}

RunReader::RunReader(const std::filesystem::path& directory, FileCheck check) {
  read_run_snapshot(directory, [&](const sqlite::Database& database) {
    contents_ = load_store_contents(database, check);
  });
}

}  // namespace evocpg::store
