#include <fmt/format.h>

#include <iostream>

#include "core/store/run_reader.hpp"
#include "experiments/cli/commands.hpp"

namespace evocpg::cli {

void add_show(CLI::App& app, ShowArgs& args) {
  CLI::App* command = app.add_subcommand("show", "Summarise a run directory");
  command->add_option("directory", args.directory, "Run directory")->required();
  command->add_flag("--json", args.json, "Print the summary as JSON");
}

namespace {

// Where each generation's time went, one row per generation; generations committed before
// stores recorded it show only their wall time.
void print_timing(const std::vector<store::GenerationRecord>& history) {
  if (history.empty()) return;
  fmt::print("time per generation (s; queueing and evaluation summed over tasks)\n");
  fmt::print("  {:>5} {:>9} {:>9} {:>9} {:>10} {:>10} {:>9} {:>7} {:>6} {:>7}\n", "gen", "wall",
             "dispatch", "queueing", "evaluation", "collection", "commit", "workers", "resent",
             "backups");
  for (const store::GenerationRecord& g : history) {
    if (!g.timing) {
      fmt::print("  {:>5} {:>9.3f} {:>9} {:>9} {:>10} {:>10} {:>9} {:>7} {:>6} {:>7}\n",
                 g.generation, g.wall_time_s, "-", "-", "-", "-", "-", "-", "-", "-");
      continue;
    }
    const BatchStats& b = g.timing->batch;
    fmt::print(
        "  {:>5} {:>9.3f} {:>9.4f} {:>9.4f} {:>10.3f} {:>10.4f} {:>9.4f} {:>7} {:>6} {:>7}\n",
        g.generation, g.wall_time_s, b.dispatch_s, b.queueing_s, b.evaluation_s, b.collection_s,
        g.timing->commit_s, b.workers_seen, b.tasks_resent,
        fmt::format("{}/{}", b.backups_won, b.backups_sent));
  }
}

// The workers evaluator.verify found computing wrong, and at which candidate.
void print_quarantines(const std::vector<store::QuarantineRecord>& quarantines) {
  if (quarantines.empty()) return;
  fmt::print("quarantined workers (their results were computed again)\n");
  for (const store::QuarantineRecord& q : quarantines) {
    fmt::print("  generation {} candidate {}: {}: {}\n", q.generation, q.candidate, q.worker,
               q.detail);
  }
}

}  // namespace

int show_command(const ShowArgs& args) {
  const store::RunReader reader(args.directory);
  const store::RunSummary& summary = reader.summary();
  if (args.json) {
    nlohmann::json json = store::to_json(summary);
    // Only when there are any: the summary of a run without them stays what it was.
    if (!reader.quarantines().empty()) {
      nlohmann::json quarantines = nlohmann::json::array();
      for (const store::QuarantineRecord& q : reader.quarantines()) {
        quarantines.push_back({{"generation", q.generation},
                               {"candidate", q.candidate},
                               {"worker", q.worker},
                               {"detail", q.detail}});
      }
      json["quarantines"] = quarantines;
    }
    std::cout << json.dump(2) << '\n';
    return 0;
  }
  fmt::print("status       {}\ngenerations  {}\nevaluations  {}\n", summary.status,
             summary.generations, summary.evaluations);
  if (!summary.termination.empty()) fmt::print("termination  {}\n", summary.termination);
  if (summary.has_best) {
    fmt::print("best fitness {:.10g}\n", summary.best_fitness);
    for (const auto& [name, value] : summary.best_parameters) {
      fmt::print("  {:<20} {:.10g}\n", name, value);
    }
  }
  print_timing(reader.history());
  print_quarantines(reader.quarantines());
  return 0;
}

}  // namespace evocpg::cli
