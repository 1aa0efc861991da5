// Opening a run's store read-only: it changes no byte of the run directory, whether the store
// is closed or left by a killed writer (with or without its -shm), reads a directory nobody may
// write, and refuses what is no store in WAL mode.
#include "core/store/read_only_store.hpp"

#include <gmock/gmock.h>
#include <grp.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/store/bad_store_error.hpp"
#include "core/store/sqlite_run_store.hpp"
#include "core/store/sqlite_statement.hpp"
#include "core/store/store_contents.hpp"
#include "core/store/store_schema.hpp"
#include "tests/core/store/command.hpp"
#include "tests/core/store/committed_run.hpp"
#include "tests/core/store/store_files.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr std::size_t kCandidates = 3;

// The committed generations the store opened read-only holds, read in one transaction.
int generations_in(const store::ReadOnlyStore& opened) {
  store::sqlite::Statement(opened.database(), "BEGIN").run();
  const int generations = static_cast<int>(
      store::load_store_contents(opened.database(), store::FileCheck::full).generations.size());
  store::sqlite::Statement(opened.database(), "COMMIT").run();
  return generations;
}

class ReadOnlyStore : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_test_directory("evocpg-read-only"); }
  void TearDown() override {
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add);
    for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
      fs::permissions(entry.path(), fs::perms::owner_all, fs::perm_options::add);
    }
    fs::remove_all(dir_);
  }

  fs::path run() const { return dir_ / "run"; }
  fs::path file() const { return store::store_file(run()); }

  // The message opening `path` read-only is refused with.
  static std::string refusal(const fs::path& path) {
    try {
      const store::ReadOnlyStore opened(path);
    } catch (const store::BadStoreError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(ReadOnlyStore, AClosedStoreIsReadWithoutChangingItsDirectory) {
  commit_run(run(), 3, kCandidates);
  const auto before = directory_contents(run());
  ASSERT_FALSE(fs::exists(file().string() + "-wal")) << "a closed store keeps a -wal";
  {
    const store::ReadOnlyStore opened(file());
    EXPECT_EQ(generations_in(opened), 3);
    EXPECT_TRUE(opened.unchanged_since_open());
    EXPECT_FALSE(fs::exists(file().string() + "-wal"));
    EXPECT_FALSE(fs::exists(file().string() + "-shm"));
  }
  EXPECT_EQ(directory_contents(run()), before) << "reading changed the run directory";
}

// The files a writer killed after `generations` commits leaves: the store, its -wal holding the
// commits and, unless `with_shm` is false, the -shm; copied into `directory` while the writer
// was between commits. (A reader in the writer's own process would share the writer's -shm,
// so a live writer is left to the tests of the command line.)
void killed_run(const fs::path& directory, int generations, bool with_shm) {
  const fs::path source = directory.parent_path() / (directory.filename().string() + "-writer");
  const auto writer = store::SqliteRunStore::create(source);
  writer->begin(committed_config());
  for (int g = 0; g < generations; ++g) {
    writer->commit(committed_generation(g, kCandidates),
                   committed_summary(g + 1, kCandidates, "running"));
  }
  fs::create_directories(directory);
  std::vector<std::string> suffixes = {"", "-wal"};
  if (with_shm) suffixes.push_back("-shm");
  for (const std::string& suffix : suffixes) {
    fs::copy_file(store::store_file(source).string() + suffix,
                  store::store_file(directory).string() + suffix);
  }
}

TEST_F(ReadOnlyStore, AKilledWritersStoreIsReadAsCommittedLeavingItsFilesAlone) {
  killed_run(run(), 2, true);
  ASSERT_GT(fs::file_size(file().string() + "-wal"), 32u) << "the commits are not in the -wal";
  const auto before = directory_contents(run());
  {
    const store::ReadOnlyStore opened(file());
    EXPECT_EQ(generations_in(opened), 2) << "the -wal's commits were not read";
    EXPECT_TRUE(opened.unchanged_since_open());
  }
  EXPECT_EQ(directory_contents(run()), before) << "reading changed the killed run's files";
}

TEST_F(ReadOnlyStore, AWalLeftWithoutItsShmIsReadFromAPrivateCopy) {
  killed_run(run(), 2, false);
  ASSERT_GT(fs::file_size(file().string() + "-wal"), 32u);
  const auto before = directory_contents(run());
  {
    const store::ReadOnlyStore opened(file());
    EXPECT_EQ(generations_in(opened), 2) << "the -wal's commits were not recovered";
  }
  EXPECT_EQ(directory_contents(run()), before) << "recovery wrote into the killed run";
  EXPECT_FALSE(fs::exists(file().string() + "-shm"));
}

TEST_F(ReadOnlyStore, SaysWhenAWriterChangedAStoreItReadWithoutLocks) {
  commit_run(run(), 2, kCandidates, false);
  const store::ReadOnlyStore opened(file());
  EXPECT_TRUE(opened.unchanged_since_open());
  {
    const auto writer = store::SqliteRunStore::open(run());
    writer->begin(committed_config());
    writer->commit(committed_generation(2, kCandidates),
                   committed_summary(3, kCandidates, "running"));
  }
  EXPECT_FALSE(opened.unchanged_since_open());
}

// Opens the store read-only as the unprivileged user `nobody` when this runs as root (whom
// file permissions do not stop), else as this user: the committed generations it reads, or -1
// when it was refused.
int generations_read_as_nobody(const fs::path& file) {
  if (::geteuid() != 0) {
    try {
      return generations_in(store::ReadOnlyStore(file));
    } catch (const store::BadStoreError&) {
      return -1;
    }
  }
  const pid_t child = ::fork();
  if (child == 0) {
    if (::setgroups(0, nullptr) != 0 || ::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(100);
    try {
      ::_exit(generations_in(store::ReadOnlyStore(file)));
    } catch (...) {
      ::_exit(101);
    }
  }
  int status = 0;
  if (child < 0 || ::waitpid(child, &status, 0) != child || !WIFEXITED(status)) return -2;
  const int code = WEXITSTATUS(status);
  return code == 101 ? -1 : code;
}

TEST_F(ReadOnlyStore, ReadsARunDirectoryNobodyMayWrite) {
  commit_run(run(), 3, kCandidates);
  // The folders on the way are open to everyone; the run itself may be read, not written.
  for (fs::path p = dir_; p != p.parent_path(); p = p.parent_path()) {
    if ((fs::status(p).permissions() & fs::perms::others_exec) == fs::perms::none) {
      GTEST_SKIP() << p << " is closed to other users";
    }
  }
  fs::permissions(dir_, fs::perms::owner_all | fs::perms::others_exec | fs::perms::group_exec);
  fs::permissions(file(), fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  fs::permissions(run(), fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                             fs::perms::group_exec | fs::perms::others_read |
                             fs::perms::others_exec);
  const auto before = directory_contents(run());
  EXPECT_EQ(generations_read_as_nobody(file()), 3);
  EXPECT_EQ(directory_contents(run()), before);
}

TEST_F(ReadOnlyStore, RefusesAFileThatIsNoSqliteDatabaseUntouched) {
  const fs::path text = dir_ / "run.sqlite";
  {
    std::ofstream out(text);
    out << std::string(200, 'x');
  }
  EXPECT_THAT(refusal(text), HasSubstr("damaged run store: not an SQLite database"));
  EXPECT_EQ(read_text(text), std::string(200, 'x'));

  const fs::path short_file = dir_ / "short.sqlite";
  {
    std::ofstream out(short_file);
    out << "SQLite format 3";
  }
  EXPECT_THAT(refusal(short_file), HasSubstr("not an SQLite database"));

  EXPECT_THAT(refusal(dir_ / "missing.sqlite"), HasSubstr("cannot read"));
}

TEST_F(ReadOnlyStore, RefusesAStoreNotInWalModeSayingHowToRestoreIt) {
  commit_run(run(), 1, kCandidates);
  run_sql(file(), "PRAGMA journal_mode=DELETE");
  const std::string before = read_text(file());
  const std::string message = refusal(file());
  EXPECT_THAT(message, HasSubstr("switched to a rollback journal"));
  EXPECT_THAT(message, HasSubstr("PRAGMA journal_mode=WAL"));
  EXPECT_EQ(read_text(file()), before);
}

TEST_F(ReadOnlyStore, RefusesADamagedHeaderNamingItsBytes) {
  commit_run(run(), 1, kCandidates);
  {
    std::fstream io(file(), std::ios::in | std::ios::out | std::ios::binary);
    io.seekp(18);
    io.put(static_cast<char>(7));
  }
  EXPECT_THAT(refusal(file()), HasSubstr("header bytes 18-19 are 7, 2 (2, 2 in WAL mode)"));
}

}  // namespace
}  // namespace evocpg::testing
