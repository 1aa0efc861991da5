#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <vector>

#include "core/store/run_reader.hpp"
#include "experiments/cli/aligned_table.hpp"
#include "experiments/cli/commands.hpp"
#include "run/csv_reader.hpp"
#include "run/run_status.hpp"

namespace evocpg::cli {

void add_show(CLI::App& app, ShowArgs& args) {
  CLI::App* command =
      app.add_subcommand("show", "Summarise a run directory, or print a sweep directory's table");
  command->add_option("directory", args.directory, "Run or sweep directory")->required();
  command->add_flag("--json", args.json, "Print the summary as JSON");
  CLI::Option* last =
      command
          ->add_option("--last", args.last,
                       "List the time of the last N generations (10); only those are read")
          ->check(CLI::NonNegativeNumber);
  command->add_flag("--all", args.all, "List every generation's time")->excludes(last);
}

namespace {

// A line of the table: what a generation's row says of its time.
struct GenerationTimeRow {
  int generation = 0;
  double wall_time_s = 0.0;
  std::optional<store::GenerationTiming> timing;
};

GenerationTimeRow time_row_of(const store::GenerationRecord& g) {
  return {g.generation, g.wall_time_s, g.timing};
}

// Where each generation's time went, one row per generation; generations committed before
// stores recorded it show only their wall time.
void print_timing(const std::vector<GenerationTimeRow>& rows, int generations) {
  if (rows.empty()) return;
  if (static_cast<int>(rows.size()) < generations) {
    fmt::print("the last {} of {} generations (--last N or --all for more)\n", rows.size(),
               generations);
  }
  fmt::print("time per generation (s; queueing and evaluation summed over tasks)\n");
  fmt::print("  {:>5} {:>9} {:>9} {:>9} {:>10} {:>10} {:>9} {:>7} {:>6} {:>7}\n", "gen", "wall",
             "dispatch", "queueing", "evaluation", "collection", "commit", "workers", "resent",
             "backups");
  for (const GenerationTimeRow& g : rows) {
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

// A sweep directory: its table, summary.csv's columns aligned, or one object per point.
int show_sweep(const ShowArgs& args) {
  const std::vector<std::vector<std::string>> rows =
      read_csv_rows(std::filesystem::path(args.directory) / "summary.csv");
  if (rows.empty()) return 0;
  const std::vector<std::string>& header = rows.front();
  if (args.json) {
    nlohmann::json points = nlohmann::json::array();
    for (std::size_t r = 1; r < rows.size(); ++r) {
      nlohmann::json point = nlohmann::json::object();
      for (std::size_t c = 0; c < header.size() && c < rows[r].size(); ++c) {
        point[header[c]] = rows[r][c];
      }
      points.push_back(point);
    }
    std::cout << nlohmann::json{{"kind", "sweep"}, {"points", points}}.dump(2) << '\n';
    return 0;
  }
  fmt::print("sweep {}: {} points\n", args.directory, rows.size() - 1);
  print_aligned(rows);
  return 0;
}

}  // namespace

int show_command(const ShowArgs& args) {
  if (is_sweep_directory(args.directory)) return show_sweep(args);
  store::RunSummary summary;
  std::vector<GenerationTimeRow> rows;
  std::vector<store::QuarantineRecord> quarantines;
  if (args.all) {
    // Every generation, each verified as it is read; only its line is kept.
    store::read_run_snapshot(args.directory, [&](const store::sqlite::Database& database) {
      rows.clear();
      summary = store::verify_store(
                    database, store::FileCheck::none,
                    [&](const store::GenerationRecord& g) { rows.push_back(time_row_of(g)); })
                    .summary;
      quarantines = store::load_quarantines(database, summary.generations);
    });
  } else {
    store::RecentContents contents =
        store::read_recent_generations(args.directory, args.last, store::StoredValues::checksummed);
    summary = contents.head.summary;
    for (const auto& g : contents.recent) rows.push_back(time_row_of(g));
    quarantines = std::move(contents.quarantines);
  }
  if (args.json) {
    nlohmann::json json = store::to_json(summary);
    // Only when there are any: the summary of a run without them stays what it was.
    if (!quarantines.empty()) {
      nlohmann::json listed = nlohmann::json::array();
      for (const store::QuarantineRecord& q : quarantines) {
        listed.push_back({{"generation", q.generation},
                          {"candidate", q.candidate},
                          {"worker", q.worker},
                          {"detail", q.detail}});
      }
      json["quarantines"] = listed;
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
  print_timing(rows, summary.generations);
  print_quarantines(quarantines);
  return 0;
}

}  // namespace evocpg::cli
