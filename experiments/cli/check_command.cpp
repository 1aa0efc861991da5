#include <fmt/format.h>

#include "core/store/run_reader.hpp"
#include "core/store/store_schema.hpp"
#include "experiments/cli/commands.hpp"

namespace evocpg::cli {

void add_check(CLI::App& app, CheckArgs& args) {
  CLI::App* command = app.add_subcommand(
      "check", "Verify a run directory's store whole, without changing it (exit 2 if damaged)");
  command->add_option("directory", args.directory, "Run directory")->required();
}

int check_command(const CheckArgs& args) {
  // Every check throws BadStoreError (exit 2) naming the first problem; reaching the report
  // means all of them passed.
  // A generation at a time: the memory it takes does not grow with the run.
  store::StoreHead head;
  std::vector<store::QuarantineRecord> quarantines;
  store::read_run_snapshot(args.directory, [&](const store::sqlite::Database& database) {
    head = store::verify_store(database, store::FileCheck::full, [](const auto&) {});
    quarantines = store::load_quarantines(database, head.summary.generations);
  });
  const store::RunSummary& summary = head.summary;
  fmt::print("{}: PRAGMA integrity_check ok\n", store::store_file(args.directory).string());
  fmt::print("schema {}, an evocpg run store; every row parsed as what was written\n",
             head.schema_version);
  fmt::print("run record: status {}, config {}, objective {}, agrees with the last generation\n",
             summary.status, head.run.config_hash, head.run.objective);
  if (summary.generations == 0) {
    fmt::print("0 generations, 0 evaluations\n");
  } else {
    fmt::print("{} generations (0..{}), each once; {} evaluations, candidates 0..n-1 of each\n",
               summary.generations, summary.generations - 1, summary.evaluations);
  }
  if (head.schema_version >= store::first_schema_with_state_once) {
    fmt::print("the optimiser's state: the last generation's, once\n");
  }
  if (head.checksums) {
    fmt::print("checksums of the run record, of every generation and of the state ok\n");
  } else {
    fmt::print(
        "no checksums: schema {} stores have none (a resume adds them); values verified as "
        "above only\n",
        head.schema_version);
  }
  if (!quarantines.empty()) {
    fmt::print("{} quarantined worker(s), each row's checksum ok\n", quarantines.size());
  }
  fmt::print("sound\n");
  return 0;
}

}  // namespace evocpg::cli
