// A damaged run store is refused (exit 2, naming where) and never changed; readers (show,
// export, check) change no byte of a run directory and see one consistent snapshot.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <thread>

#include "core/store/sqlite_database.hpp"
#include "tests/core/store/command.hpp"
#include "tests/core/store/run_history.hpp"
#include "tests/core/store/store_files.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Where a test keeps its runs: `name` in TMPDIR, unless a folder on its path is closed to
// other users (a checkout in a mkdtemp folder, mode 0700), for some tests read the runs as
// `nobody`; then in /tmp, with the pid in the name, since other checkouts share it.
fs::path scratch_folder(const std::string& name) {
  const fs::path base = fs::absolute(fs::temp_directory_path());
  for (fs::path folder = base;; folder = folder.parent_path()) {
    struct stat status {};
    if (::stat(folder.c_str(), &status) != 0 || (status.st_mode & S_IXOTH) == 0) {
      return fs::path("/tmp") / (name + "-" + std::to_string(::getpid()));
    }
    if (folder == folder.parent_path()) return base / name;
  }
}

class StoreIntegrity : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scratch_folder(
        "evocpg-store-integrity-" +
        std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    remove_tree(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { remove_tree(dir_); }

  static void remove_tree(const fs::path& path) {
    std::error_code error;
    if (fs::exists(path, error)) {
      fs::permissions(path, fs::perms::owner_all, fs::perm_options::add, error);
      for (const auto& entry : fs::recursive_directory_iterator(path, error)) {
        fs::permissions(entry.path(), fs::perms::owner_all, fs::perm_options::add, error);
      }
    }
    fs::remove_all(path, error);
  }

  int evocpg(const std::vector<std::string>& arguments) {
    fs::remove(log());
    return run_evocpg(arguments, log());
  }
  fs::path log() const { return dir_ / "evocpg.log"; }
  static std::string f1() { return std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml"; }

  // A finished f1 run of 4 generations of 20 evaluations.
  fs::path finished_run(const std::string& name = "run") {
    const fs::path run = dir_ / name;
    EXPECT_EQ(evocpg({"run", f1(), "qea.generations=3", "--out", run.string()}), 0)
        << read_text(log());
    return run;
  }

  // `export` into a fresh directory: its exit status and the two files it wrote.
  struct Export {
    int status = -1;
    std::string generations;
    std::string evaluations;
  };
  Export export_csv(const fs::path& run) {
    const fs::path csv = dir_ / "csv";
    fs::remove_all(csv);
    Export result;
    result.status = evocpg({"export", run.string(), "--csv", csv.string()});
    result.generations = read_text(csv / "generations.csv");
    result.evaluations = read_text(csv / "evaluations.csv");
    return result;
  }

  // Every reader and `resume` on a damaged store: exit 2 naming `where`, the directory as it was.
  void expect_refused_untouched(const fs::path& run, const std::vector<std::string>& where,
                                const std::string& label) {
    const auto before = directory_contents(run);
    for (const std::string command : {"show", "export", "check", "resume"}) {
      std::vector<std::string> arguments{command, run.string()};
      if (command == "export")
        arguments.insert(arguments.end(), {"--csv", (dir_ / "csv").string()});
      EXPECT_EQ(evocpg(arguments), 2) << label << ": " << command << ": " << read_text(log());
      for (const auto& part : where) {
        EXPECT_THAT(read_text(log()), HasSubstr(part)) << label << ": " << command;
      }
      EXPECT_EQ(directory_contents(run), before)
          << label << ": " << command << " changed the store";
    }
  }

  fs::path dir_;
};

std::string flipped(std::string bytes, std::size_t position, unsigned char mask) {
  bytes[position] = static_cast<char>(static_cast<unsigned char>(bytes[position]) ^ mask);
  return bytes;
}

// Positions of every kind of byte in the file: the header's fields, the schema's text, row
// payloads (JSON, numbers, bit strings, status words), page headers and free space, spread
// evenly over the file.
std::vector<std::size_t> flip_positions(const std::string& bytes) {
  std::set<std::size_t> positions{0,  16, 18, 19, 20, 24, 28, 32, 36,  40,  44,  48,  52,
                                  56, 60, 63, 64, 68, 71, 92, 96, 100, 101, 103, 105, 107};
  for (const std::string text :
       {"CREATE TABLE evaluations", "best_parameters", "\"cpg.w1\":", "finished",
        "generation limit", "\"format\"", "\"period\":", "[0.", "0110", "1001", "ok"}) {
    const std::size_t at = bytes.find(text);
    if (at != std::string::npos) positions.insert(at + text.size() - 1);
  }
  const std::size_t sampled = 64;
  for (std::size_t k = 0; k < sampled; ++k) {
    positions.insert((k * bytes.size() + (k * 7919) % 4096) / sampled % bytes.size());
  }
  return {positions.begin(), positions.end()};
}

TEST_F(StoreIntegrity, EveryByteFlipIsRefusedOrChangesNothingExported) {
  const fs::path pristine = finished_run("pristine");
  const fs::path file = pristine / "run.sqlite";
  const std::string bytes = read_text(file);
  ASSERT_EQ(directory_contents(pristine).size(), 1u) << "a finished run is one file";
  const Export reference = export_csv(pristine);
  ASSERT_EQ(reference.status, 0) << read_text(log());
  ASSERT_EQ(evocpg({"show", "--json", pristine.string()}), 0);
  const std::string shown = read_text(log());

  const fs::path run = dir_ / "run";
  int refused = 0;
  int harmless = 0;
  const std::vector<std::size_t> positions = flip_positions(bytes);
  ASSERT_GE(positions.size(), 48u);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const std::size_t at = positions[i];
    const unsigned char mask = i % 2 ? 0xff : 0x01;
    const std::string label = "byte " + std::to_string(at) + " ^ " + std::to_string(mask);
    fs::remove_all(run);
    fs::create_directories(run);
    const std::string damaged = flipped(bytes, at, mask);
    std::ofstream(run / "run.sqlite", std::ios::binary) << damaged;

    const Export exported = export_csv(run);
    ASSERT_TRUE(exported.status == 0 || exported.status == 2)
        << label << ": export exited " << exported.status << ": " << read_text(log());
    if (exported.status == 0) {
      EXPECT_EQ(exported.generations, reference.generations) << label;
      EXPECT_EQ(exported.evaluations, reference.evaluations) << label;
      ++harmless;
    } else {
      EXPECT_THAT(read_text(log()), HasSubstr("run.sqlite")) << label;
      ++refused;
    }
    // show and resume read the run record, the state and the last generations, without
    // SQLite's check of every page: they refuse damage in what they read, and what they do
    // not refuse reads as it was written. What export accepts, they accept.
    const int show = evocpg({"show", "--json", run.string()});
    EXPECT_TRUE(show == 0 || show == 2) << label << ": show exited " << show;
    if (show == 0) {
      EXPECT_EQ(read_text(log()), shown) << label;
    }
    if (exported.status == 0) {
      EXPECT_EQ(show, 0) << label << ": " << read_text(log());
    }
    const int resume = evocpg({"resume", run.string()});
    EXPECT_TRUE(resume == 0 || resume == 2) << label << ": resume exited " << resume;
    if (exported.status == 0) {
      EXPECT_EQ(resume, 0) << label << ": " << read_text(log());
    }
    EXPECT_EQ(directory_contents(run),
              (std::map<std::string, std::string>{{"run.sqlite", damaged}}))
        << label << ": the store was changed";
  }
  std::cout << positions.size() << " single-byte flips of a " << bytes.size()
            << "-byte store: " << refused << " refused (exit 2), " << harmless
            << " changed nothing exported (exit 0)\n";
}

TEST_F(StoreIntegrity, DamagedRowsAndTablesAreRefusedNamingWhere) {
  const fs::path pristine = finished_run("pristine");
  struct Case {
    std::string label;
    std::string sql;
    std::vector<std::string> where;
  };
  const std::vector<Case> cases{
      {"dropped evaluations", "DROP TABLE evaluations", {"table evaluations"}},
      {"dropped generations", "DROP TABLE generations", {"table generations"}},
      {"dropped run", "DROP TABLE run", {"table run"}},
      {"best_parameters {",
       "UPDATE run SET best_parameters = '{'",
       {"table run", "best_parameters"}},
      {"optimizer state {}",
       "UPDATE optimizer_states SET state = '{}' WHERE generation = 3",
       {"table optimizer_states", "generation 3"}},
      {"optimizer state edited",
       "UPDATE optimizer_states SET state = replace(state, '1', '2') WHERE generation = 3",
       {"table optimizer_states", "generation 3"}},
      {"optimizer state missing",
       "DELETE FROM optimizer_states",
       {"table optimizer_states", "generation 3", "missing"}},
      {"optimizer state of another generation",
       "UPDATE optimizer_states SET generation = 2",
       {"table optimizer_states", "generation 2"}},
      {"dropped optimizer_states", "DROP TABLE optimizer_states", {"table optimizer_states"}},
      {"run record's count", "UPDATE run SET generations = 3", {"table run", "checksum"}},
      {"duplicate last generation",
       "ALTER TABLE generations RENAME TO old; CREATE TABLE generations AS SELECT * FROM old; "
       "INSERT INTO generations SELECT * FROM old WHERE generation = 3; DROP TABLE old",
       {"table generations", "generation 3"}},
      {"missing last generation",
       "DELETE FROM generations WHERE generation = 3",
       {"table generations", "generation 3"}},
      {"missing evaluation",
       "DELETE FROM evaluations WHERE generation = 1 AND candidate = 5",
       {"table evaluations", "generation 1", "candidate 5"}},
      {"unknown status",
       "UPDATE evaluations SET status = 'okay' WHERE generation = 2 AND candidate = 3",
       {"table evaluations", "generation 2", "candidate 3", "status"}},
      {"bit string",
       "UPDATE evaluations SET bits = '2' || substr(bits, 2) WHERE generation = 0 AND "
       "candidate = 0",
       {"table evaluations", "generation 0", "candidate 0", "bits"}},
      {"values",
       "UPDATE evaluations SET parameter_values = '[1,' WHERE generation = 2 AND "
       "candidate = 7",
       {"table evaluations", "generation 2", "candidate 7", "parameter_values"}},
      {"metric",
       "UPDATE evaluations SET metrics = '{\"period\": \"x\"}' WHERE generation = 1 AND "
       "candidate = 0",
       {"table evaluations", "generation 1", "candidate 0", "metrics"}},
      {"number as text",
       "UPDATE generations SET best_fitness = 'abc' WHERE generation = 1",
       {"table generations", "generation 1", "best_fitness"}},
      {"journal_mode=DELETE", "PRAGMA journal_mode = DELETE", {"journal_mode"}},
  };
  const fs::path run = dir_ / "run";
  for (const Case& c : cases) {
    fs::remove_all(run);
    fs::copy(pristine, run);
    run_sql(run / "run.sqlite", c.sql);
    expect_refused_untouched(run, c.where, c.label);
  }
}

// Checksums catch an edited state; a schema-1 store has none, so the optimiser's own refusal
// of the state must be the bad store it is.
TEST_F(StoreIntegrity, AStateTheOptimizerCannotLoadIsRefused) {
  const fs::path run = finished_run();
  downgrade_to_schema_1(run / "run.sqlite", optimizer_states(run));
  run_sql(run / "run.sqlite",
          "UPDATE run SET status = 'interrupted'; "
          "UPDATE generations SET optimizer_state = '{}' WHERE generation = 3");
  const auto before = directory_contents(run);
  EXPECT_EQ(evocpg({"resume", run.string()}), 2) << read_text(log());
  EXPECT_THAT(read_text(log()),
              HasSubstr("table generations, generation 3: column optimizer_state"));
  EXPECT_EQ(directory_contents(run), before);
}

// A store file the user may not read, and one in a folder the user may not enter (whether a
// store is there at all cannot be told): both are bad stores, exit 2, naming the file.
TEST_F(StoreIntegrity, AnUnreadableStoreIsRefused) {
  const fs::path run = finished_run();
  fs::create_directories(dir_ / "csv");
  fs::permissions(dir_ / "csv", fs::perms::all);
  const auto refused = [&](const std::string& how) {
    for (const std::string command : {"show", "export", "check", "resume"}) {
      std::vector<std::string> arguments{command, run.string()};
      if (command == "export") {
        arguments.insert(arguments.end(), {"--csv", (dir_ / "csv").string()});
      }
      fs::remove(log());
      EXPECT_EQ(run_as_nobody(arguments, log()), 2)
          << how << ", " << command << ": " << read_text(log());
      EXPECT_THAT(read_text(log()), HasSubstr("run.sqlite")) << how << ", " << command;
      EXPECT_THAT(read_text(log()), HasSubstr("ermission denied")) << how << ", " << command;
    }
  };
  fs::permissions(run / "run.sqlite", fs::perms::none);
  refused("unreadable file");
  fs::permissions(run / "run.sqlite", fs::perms::owner_read | fs::perms::owner_write |
                                          fs::perms::others_read | fs::perms::group_read);
  fs::permissions(run, fs::perms::owner_all);
  refused("folder closed to others");
}

TEST_F(StoreIntegrity, ChecksAnIntactStoreAndSaysWhatItChecked) {
  const fs::path run = finished_run();
  ASSERT_EQ(evocpg({"check", run.string()}), 0) << read_text(log());
  const std::string report = read_text(log());
  EXPECT_THAT(report, HasSubstr("integrity_check ok"));
  EXPECT_THAT(report, HasSubstr("4 generations"));
  EXPECT_THAT(report, HasSubstr("80 evaluations"));
  EXPECT_THAT(report, HasSubstr("checksums"));
}

// A run killed with SIGKILL once `generations` generations are committed: its -wal and -shm
// stay behind, as after a crash.
fs::path killed_run(const fs::path& dir, int generations) {
  const fs::path run = dir / "killed";
  const fs::path log = dir / "killed.log";
  Command command({"run", std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml",
                   "qea.generations=100000", "--out", run.string()},
                  log);
  // Bounded by the run itself: it commits a generation every few milliseconds.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  auto committed = [&log] {
    std::ifstream in(log);
    int lines = 0;
    for (std::string line; std::getline(in, line);) lines += line.rfind("gen ", 0) == 0;
    return lines;
  };
  while (committed() < generations && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  command.kill_hard();
  return run;
}

TEST_F(StoreIntegrity, ReadersChangeNoByteOfAFinishedOrKilledRun) {
  const fs::path finished = finished_run("finished");
  const fs::path killed = killed_run(dir_, 5);
  ASSERT_TRUE(fs::exists(killed / "run.sqlite-wal")) << "the killed run left no -wal";
  // Its -wal without the -shm, as a copy of the files that matter would leave it.
  const fs::path without_shm = dir_ / "without-shm";
  fs::create_directories(without_shm);
  fs::copy_file(killed / "run.sqlite", without_shm / "run.sqlite");
  fs::copy_file(killed / "run.sqlite-wal", without_shm / "run.sqlite-wal");
  for (const fs::path& run : {finished, killed, without_shm}) {
    const auto before = directory_contents(run);
    for (const std::vector<std::string>& arguments :
         {std::vector<std::string>{"show", run.string()},
          {"show", "--json", run.string()},
          {"export", run.string(), "--csv", (dir_ / "csv").string()},
          {"check", run.string()}}) {
      EXPECT_EQ(evocpg(arguments), 0) << arguments[0] << " " << run << ": " << read_text(log());
      EXPECT_EQ(directory_contents(run), before) << arguments[0] << " changed " << run;
    }
  }
  const auto rows = read_csv(dir_ / "csv" / "generations.csv");
  EXPECT_GE(rows.size(), 6u) << "the killed run's committed generations are exported";
}

// What a writer killed as it opened its store may leave beside it: an empty -wal, or one of
// just its header beside a -shm it never filled in. Neither holds a transaction, so readers
// read the file alone, and a resume goes on from it.
TEST_F(StoreIntegrity, AWalWithoutAFrameIsReadAsTheFileAlone) {
  const fs::path finished = finished_run("finished");
  const Export reference = export_csv(finished);
  ASSERT_EQ(reference.status, 0) << read_text(log());
  // A real header: the first bytes of the -wal a connection writes.
  const fs::path scratch = dir_ / "scratch";
  fs::create_directories(scratch);
  fs::copy_file(finished / "run.sqlite", scratch / "run.sqlite");
  std::string header;
  {
    store::sqlite::Database writer(scratch / "run.sqlite",
                                   store::sqlite::Database::Mode::read_write);
    writer.execute("CREATE TABLE scratch (x)");
    header = read_text(scratch / "run.sqlite-wal").substr(0, 32);
  }
  const auto leave = [&](const std::string& name, const std::string& wal,
                         const std::optional<std::string>& shm) {
    const fs::path run = dir_ / name;
    fs::create_directories(run);
    fs::copy_file(finished / "run.sqlite", run / "run.sqlite");
    std::ofstream(run / "run.sqlite-wal", std::ios::binary) << wal;
    if (shm) std::ofstream(run / "run.sqlite-shm", std::ios::binary) << *shm;
    return run;
  };
  for (const fs::path& run : {leave("empty-wal", "", std::nullopt),
                              leave("header-only-wal", header, std::string(32768, '\0'))}) {
    const auto before = directory_contents(run);
    EXPECT_EQ(evocpg({"check", run.string()}), 0) << run << ": " << read_text(log());
    EXPECT_EQ(evocpg({"show", "--json", run.string()}), 0) << run << ": " << read_text(log());
    const Export exported = export_csv(run);
    EXPECT_EQ(exported.status, 0) << run << ": " << read_text(log());
    EXPECT_EQ(exported.generations, reference.generations) << run;
    EXPECT_EQ(exported.evaluations, reference.evaluations) << run;
    EXPECT_EQ(directory_contents(run), before) << "a reader changed " << run;
    EXPECT_EQ(evocpg({"resume", run.string(), "qea.generations=5"}), 0)
        << run << ": " << read_text(log());
    EXPECT_EQ(evocpg({"check", run.string()}), 0) << run << ": " << read_text(log());
  }
}

TEST_F(StoreIntegrity, ReadersReadARunDirectoryNoOneMayWrite) {
  const fs::path finished = finished_run("finished");
  const fs::path killed = killed_run(dir_, 5);
  fs::create_directories(dir_ / "csv");
  fs::permissions(dir_ / "csv", fs::perms::all);
  for (const fs::path& run : {finished, killed}) {
    const auto before = directory_contents(run);
    ASSERT_EQ(std::system(("chmod -R a-w " + run.string()).c_str()), 0);
    for (const std::vector<std::string>& arguments :
         {std::vector<std::string>{"show", run.string()},
          {"export", run.string(), "--csv", (dir_ / "csv").string()},
          {"check", run.string()}}) {
      fs::remove(log());
      EXPECT_EQ(run_as_nobody(arguments, log()), 0)
          << arguments[0] << " as nobody " << run << ": " << read_text(log());
      EXPECT_EQ(directory_contents(run), before) << arguments[0] << " changed " << run;
      // Root may write anyway; a reader still must not.
      EXPECT_EQ(evocpg(arguments), 0) << arguments[0] << " " << run << ": " << read_text(log());
      EXPECT_EQ(directory_contents(run), before) << arguments[0] << " changed " << run;
    }
  }
}

// An export taken while the run commits: every evaluation's generation has a row, and each
// generation holds as many evaluations as its row says, in candidate order.
void expect_consistent_export(const fs::path& csv, const std::string& label) {
  const auto generations = read_csv(csv / "generations.csv");
  const auto evaluations = read_csv(csv / "evaluations.csv");
  ASSERT_FALSE(generations.empty()) << label;
  ASSERT_FALSE(evaluations.empty()) << label;
  std::map<std::string, int> expected;
  for (std::size_t i = 1; i < generations.size(); ++i) {
    EXPECT_EQ(generations[i][0], std::to_string(i - 1)) << label;
    expected[generations[i][0]] = std::stoi(generations[i][3]);
  }
  std::map<std::string, int> counted;
  for (std::size_t i = 1; i < evaluations.size(); ++i) {
    const std::string& generation = evaluations[i][0];
    EXPECT_TRUE(expected.count(generation)) << label << ": generation " << generation;
    EXPECT_EQ(evaluations[i][1], std::to_string(counted[generation]++)) << label;
  }
  EXPECT_EQ(counted, expected) << label;
}

TEST_F(StoreIntegrity, ExportDuringARunSeesOneConsistentSnapshot) {
  const fs::path run = dir_ / "run";
  Command command({"run", f1(), "qea.generations=100000", "--out", run.string()}, dir_ / "run.log");
  // Exports race the commits; 30 of them cover many commits (without one snapshot, a third of
  // them failed). Each starts once the run has committed a generation the export before did
  // not see, whatever the machine's pace; the limit only catches a run that stopped committing.
  constexpr int exports = 30;
  std::size_t last_rows = 0;
  int grew = 0;
  int seen = 0;
  for (int e = 0; e < exports; ++e) {
    ASSERT_TRUE(
        eventually([&] { return committed_generations(run) > seen; }, std::chrono::minutes(2)))
        << "export " << e << ": " << read_text(dir_ / "run.log");
    const fs::path csv = dir_ / ("csv" + std::to_string(e % 2));
    fs::remove_all(csv);
    fs::remove(log());
    const int status = run_evocpg({"export", run.string(), "--csv", csv.string()}, log());
    ASSERT_EQ(status, 0) << "export " << e << ": " << read_text(log());
    expect_consistent_export(csv, "export " + std::to_string(e));
    // What this export saw (the run may have committed more since the wait ended).
    seen = static_cast<int>(read_csv(csv / "generations.csv").size()) - 1;
    const std::size_t rows = read_csv(csv / "evaluations.csv").size();
    grew += rows > last_rows;
    last_rows = rows;
    fs::remove(log());
    ASSERT_EQ(run_evocpg({"show", "--json", run.string()}, log()), 0) << read_text(log());
  }
  command.kill_hard();
  EXPECT_EQ(grew, exports) << "each export saw more of the run than the one before";
}

}  // namespace
}  // namespace evocpg::testing
