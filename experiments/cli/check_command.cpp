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
  const store::RunReader reader(args.directory, store::FileCheck::full);
  const store::RunSummary& summary = reader.summary();
  const auto& history = reader.history();
  fmt::print("{}: PRAGMA integrity_check ok\n", store::store_file(args.directory).string());
  fmt::print("schema {}, an evocpg run store; every row parsed as what was written\n",
             reader.schema_version());
  fmt::print("run record: status {}, config {}, objective {}, agrees with the last generation\n",
             summary.status, reader.run().config_hash, reader.run().objective);
  if (history.empty()) {
    fmt::print("0 generations, 0 evaluations\n");
  } else {
    fmt::print("{} generations (0..{}), each once; {} evaluations, candidates 0..n-1 of each\n",
               history.size(), history.back().generation, summary.evaluations);
  }
  if (reader.checksums_verified()) {
    fmt::print("checksums of the run record and of every generation ok\n");
  } else {
    fmt::print(
        "no checksums: schema {} stores have none (a resume adds them); values verified as "
        "above only\n",
        reader.schema_version());
  }
  if (!reader.quarantines().empty()) {
    fmt::print("{} quarantined worker(s), each row's checksum ok\n", reader.quarantines().size());
  }
  fmt::print("sound\n");
  return 0;
}

}  // namespace evocpg::cli
